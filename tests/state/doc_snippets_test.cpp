// The state/ headers' "Minimal use" blocks, compiled and run: the text between the markers is the
// header's (cmake/check_doc_snippets.cmake compares them), the checks after it say what it promises.
#include <wolfpack/state/state_block.hpp>
#include <wolfpack/state/state_composite.hpp>
#include <wolfpack/state/state_key.hpp>
#include <wolfpack/state/time_stamp.hpp>
#include <wolfpack/state/time_stamp_io.hpp>

#include <catch2/catch.hpp>

#include <iostream>
#include <vector>

namespace state_docs {
using namespace wolfpack;

// What the snippets call "solver": it records the blocks handed to it.
struct RecordingSolver {
  std::vector<std::pair<double*, int>> blocks;
  void addParameterBlock(double* data, int size) { blocks.emplace_back(data, size); }
  void add(double* data, int size) { blocks.emplace_back(data, size); }
};

// doc-snippet: include/wolfpack/state/state_key.hpp
using G = key::O::Group<double, 3>;                 // lie::SO3<double>
using G2 = KeyGroup<key::O, Space2d>;               // lie::SO2<double>
static_assert(key::ImuBias::kName == "B");
struct Depth { static constexpr meta::FixedString kName{"D"};       // a key of your own
               template <class S, int Dim> using Group = lie::Rn<S, 1>; };
static_assert(StateKey<Depth>);
// doc-snippet-end
static_assert(std::is_same_v<G, lie::SO3<double>> && std::is_same_v<G2, lie::SO2<double>>);

}  // namespace state_docs

using namespace state_docs;

TEST_CASE("doc snippet: state/time_stamp.hpp", "[state][docs]") {
  const TimeStamp t = TimeStamp::fromSeconds(1.51);
  const Duration tolerance = Duration::fromMicroseconds(1);
  // doc-snippet: include/wolfpack/state/time_stamp.hpp
  TimeStamp t0 = TimeStamp::fromSeconds(1.5);          // 1'500'000'000 ns
  TimeStamp t1 = t0 + Duration::fromMilliseconds(10);
  Duration dt = t1 - t0;                                // 10 ms; t0 - t1 is -10 ms
  double dt_s = dt.seconds();                           // 0.01, for the integrator
  bool same = abs(t1 - t) <= tolerance;                 // stamps compare within a tolerance
  std::cout << t1;                                      // "1.510000000" (state/time_stamp_io.hpp)
  SecondsText text = secondsText(t1);                   // the same text, without iostream: text.view()
  // doc-snippet-end
  std::cout << '\n';
  CHECK(t0.ns() == 1'500'000'000);
  CHECK((t0 - t1).ns() == -10'000'000);
  CHECK(dt_s == Approx(0.01));
  CHECK(same);
  CHECK(text.view() == "1.510000000");
}

namespace {
// The snippet returns early when the prior is refused: a function of its own.
struct BlockSeen {
  bool finished = false, fixed = false, has_prior = false;
};
void blockSnippet(RecordingSolver& solver, BlockSeen& seen) {
  // doc-snippet: include/wolfpack/state/state_block.hpp
  StateBlock<lie::SO3d> R_w_b;                        // identity, estimated, no prior
  R_w_b.plus(Eigen::Vector3d(0, 0, 0.1));             // R ← R ⊕ τ = R·Exp(τ), in place
  lie::SO3d R = R_w_b.value();                        // a copy
  lie::Map<lie::SO3d> m = R_w_b.map();                // a view of the same storage
  solver.addParameterBlock(R_w_b.data(), R_w_b.kAmbientDim);
  if (R_w_b.setPrior(lie::SO3d::identity(), 0.01 * Eigen::Matrix3d::Identity()) != PriorStatus::kOk) return;
  R_w_b.fix();
  // doc-snippet-end
  CHECK(R.isApprox(lie::SO3d::exp(Eigen::Vector3d(0, 0, 0.1))));
  CHECK(m.coeffs().data() == R_w_b.data());
  seen = {.finished = true, .fixed = R_w_b.fixed(), .has_prior = R_w_b.hasPrior()};
}
}  // namespace

TEST_CASE("doc snippet: state/state_block.hpp", "[state][docs]") {
  RecordingSolver solver;
  BlockSeen seen;
  blockSnippet(solver, seen);
  REQUIRE(seen.finished);
  CHECK(solver.blocks.size() == 1);
  CHECK(solver.blocks[0].second == 4);
  CHECK(seen.fixed);
  CHECK(seen.has_prior);
}

TEST_CASE("doc snippet: state/state_composite.hpp", "[state][docs]") {
  RecordingSolver solver;
  const Eigen::Vector3d p(1, 2, 3), v(0.1, 0.2, 0.3), dtheta(0, 0, 0.2);
  const Eigen::Quaterniond q(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitY()));
  const StateComposite<Space3d, key::P, key::O, key::V> y{lie::R3d(Eigen::Vector3d::Zero()), lie::SO3d(q), lie::R3d(v)};
  // doc-snippet: include/wolfpack/state/state_composite.hpp
  using Frame = StateComposite<Space3d, key::P, key::O, key::V>;    // tangent: [δp(3) δθ(3) δv(3)]
  Frame x{lie::R3d(p), lie::SO3d(q), lie::R3d(v)};
  x.get<key::O>().plus(dtheta);                      // one block
  x.get<"V">().fix();                                // by name
  Frame::Tangent d = x.minus(y);                     // x ⊖ y, 9-vector
  x.plus(d);                                         // every block, its segment of d
  static_assert(Frame::kTangentOffset<key::V> == 6);
  x.forEachBlock([&](auto /*key*/, auto& block) { solver.add(block.data(), block.kAmbientDim); });
  // doc-snippet-end
  CHECK(d.segment<3>(0).isApprox(p));
  CHECK(d.segment<3>(3).isApprox(dtheta));
  CHECK(d.segment<3>(6).isZero());
  CHECK(x.get<key::V>().fixed());
  CHECK(solver.blocks.size() == 3);
}
