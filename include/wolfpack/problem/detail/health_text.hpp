// wolfpack/problem/detail/health_text.hpp — the definition of describe(Health) (health.hpp): inline
// for header-only use, compiled once in wolfpack::diagnostics (src/problem/diagnostics.cpp) otherwise
// (tree/detail/diagnostics_inline.hpp).
#pragma once

#include <wolfpack/problem/health.hpp>

#include <cstddef>
#include <cstdio>
#include <string>

namespace wolfpack {

WOLFPACK_DIAGNOSTICS_INLINE std::string describe(const Health& h) {
  std::string out;
  for (const ProcessorHealth& p : h.processors) {
    out += "  " + p.sensor + "/" + p.processor + ": " + std::to_string(p.data()) + " data, " +
           std::to_string(p.statuses[0]) + " ok, " + std::to_string(p.refused()) + " refused";
    std::string why;
    for (std::size_t s = 1; s < motion::kStatusCount; ++s) {
      if (p.statuses[s] == 0) continue;
      why += (why.empty() ? "" : ", ") + std::to_string(p.statuses[s]) + " " +
             std::string(motion::shortName(static_cast<motion::Status>(s)));
    }
    if (!why.empty()) out += " (" + why + ")";
    out += "; late " + std::to_string(p.stats.late) + ", factors not made " + std::to_string(p.stats.invalid_factors) +
           ", restarts " + std::to_string(p.stats.restarts) + "\n";
  }
  if (!h.factors.empty()) {
    const auto text = [](double v) {
      char s[32];
      std::snprintf(s, sizeof s, "%.3g", v);
      return std::string(s);
    };
    out += "  factors after the last solve:";
    for (const FactorConsistency& c : h.factors)
      out += " " + c.factor + " " + std::to_string(c.count) + " (chi2/dim " + text(c.chi2PerDim()) + ")";
    out += "\n";
    for (const FactorConsistency& c : h.factors) {
      if (!c.disagrees()) continue;
      out += "  DISAGREEMENT: " + c.factor + " factors have chi2/dim " + text(c.chi2PerDim()) + " > " +
             text(FactorConsistency::kDisagreement) +
             " at the estimate: they disagree with the rest of the model (a stream in another frame or unit, "
             "a noise model too optimistic, a wrong calibration?)\n";
    }
  }
  return out;
}

}  // namespace wolfpack
