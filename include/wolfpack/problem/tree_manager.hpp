// wolfpack/problem/tree_manager.hpp — policies that bound the tree: keep everything, a sliding
// window of N keyframes, or a dual-rate window.
//
// What: a tree manager is a Problem part with `kIsTreeManager`, a `Params` struct and
// `keyframeAdded(tree)`, called after every new keyframe has been broadcast and joined.
//   KeepAll         removes nothing (the default).
//   SlidingWindow   keeps the newest `window` keyframes; the one leaving is marginalized into a
//                   Gaussian prior on its Markov blanket (`oldest: "marginalize"`,
//                   problem/marginalization.hpp: what it knew stays), or the new oldest keyframe is
//                   fixed (`oldest: "fix"`, the default) or given a prior at its current estimate
//                   with `prior_sigma` per key (`oldest: "prior"`); landmarks that only the removed keyframes
//                   observed are removed (`remove_orphan_landmarks`), unless they carry a fixed
//                   block or a prior (a known map) — a landmark not observed yet always stays.
//   DualRateWindow  keeps the newest `recent` keyframes dense and, older than those, one keyframe
//                   in `rate`, up to `window` keyframes in all. The motion factors on both sides
//                   of a thinned keyframe are joined into one (motion::join, as WOLF merges
//                   them), so the sparse part stays connected by motion.
// Memory stays bounded: removed nodes free pool slots that the next keyframe reuses.
//
// WARNING
//  * With "fix" or "prior" the new oldest keyframe is anchored at its current estimate and the
//    information before it is dropped: heading and calibration are then only as observable as the
//    window makes them (imu_gnss, windows of 2–20 keyframes: heading errors of 40–100°; with
//    "marginalize" 3°). Solve at least once per window, or keyframes that were never solved get
//    fixed (or marginalized) at their dead-reckoned values.
//  * A keyframe that cannot be marginalized (no factor can be evaluated) is removed as with "fix"
//    and counted (marginalize_failed).
//
// Invariants: after keyframeAdded, the tree holds at most `window` keyframes; the oldest one's
// active blocks are fixed, carry a prior, or are held by a marginalization prior; tree.check()
// still holds.
#pragma once

#include <wolfpack/factor/factor.hpp>
#include <wolfpack/factor/marginal_prior.hpp>
#include <wolfpack/meta/type_list.hpp>
#include <wolfpack/motion/motion_factor.hpp>
#include <wolfpack/motion/preintegrator.hpp>
#include <wolfpack/motion/status.hpp>
#include <wolfpack/problem/composition.hpp>
#include <wolfpack/problem/marginalization.hpp>
#include <wolfpack/tree/tree.hpp>

#include <Eigen/Core>

#include <cstddef>
#include <iterator>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace wolfpack {

template <class T>
concept TreeManagerPolicy = requires { T::kIsTreeManager; };

struct KeepAll {
  static constexpr bool kIsTreeManager = true;
  struct Params {};
  explicit KeepAll(const Params& = {}) {}
  template <class TreeT>
  void keyframeAdded(TreeT&) {}
};

/// What happens when the oldest keyframe leaves the window: the new oldest is fixed (kFix) or given
/// a prior at its estimate (kPrior), or the one leaving is marginalized into a Gaussian prior on its
/// Markov blanket (kMarginalize, problem/marginalization.hpp), which keeps what it knew.
enum class OldestPolicy : std::uint8_t { kFix, kPrior, kMarginalize };

namespace detail {
/// Why window parameters cannot work, or nullptr: a window under 2 keyframes holds no motion factor,
/// and a window of 2 that fixes (or re-priors) its oldest keyframe keeps one free keyframe and drops
/// what the removed one knew at every slide — it diverged silently (issue 14).
inline const char* windowProblem(std::size_t window, OldestPolicy oldest) {
  if (window < 2) return "must be >= 2";
  if (window == 2 && oldest != OldestPolicy::kMarginalize)
    return "a window of 2 that fixes or re-priors its oldest keyframe forgets everything at each slide "
           "(it diverges): use \"oldest\": \"marginalize\" or a window of at least 3";
  return nullptr;
}
template <class P>
const P& checkedWindow(const P& p) {
  if (const char* why = windowProblem(p.window, p.oldest))
    throw std::invalid_argument(std::string("wolfpack tree manager: window ") + std::to_string(p.window) + ": " + why);
  return p;
}

/// What a window counts (SlidingWindow's and DualRateWindow's public fields).
struct WindowCounts {
  std::size_t removed_total = 0;       // keyframes removed
  std::size_t marginalized_total = 0;  // of them, whose information stayed as a prior
  std::size_t marginalize_failed = 0;  // could not be marginalized: removed, the new oldest fixed
};

struct WindowCommon {
  // Removes oldest keyframes down to `keep`; with kMarginalize, each one's information stays as a
  // prior on its blanket (added before the removal, so the blanket stays active). Returns what the
  // new oldest keyframe then needs (anchorOldest): kFix when the last one could not be marginalized
  // (no evaluable factor, nothing left to inform), else the policy.
  template <class TreeT>
  static OldestPolicy removeOldest(TreeT& tree, std::size_t keep, OldestPolicy policy, WindowCounts& counts) {
    OldestPolicy anchor = policy;
    while (tree.numFrames() > keep) {
      const auto h = tree.firstFrame();
      if (policy == OldestPolicy::kMarginalize) {
        const auto m = marginalizeFrame(tree, h);
        const bool kept = m && tree.addMarginalPrior(std::move(m->prior), m->blanket);
        counts.marginalized_total += kept;
        counts.marginalize_failed += !kept;
        anchor = kept ? policy : OldestPolicy::kFix;
      }
      tree.remove(TreeT::ref(h));
      ++counts.removed_total;
    }
    return anchor;
  }
  // Fix, or put a prior at the current value on, every active block of the oldest keyframe; with
  // kMarginalize nothing (the marginal prior holds it) unless the last marginalization failed.
  template <class TreeT>
  static void anchorOldest(TreeT& tree, OldestPolicy policy, double prior_sigma) {
    if (policy == OldestPolicy::kMarginalize) return;
    const auto h = tree.firstFrame();
    auto* f = tree.frame(h);
    if (!f) return;
    const tree::NodeRef ref = TreeT::ref(h);
    f->blocks.forEach([&](auto k, auto, auto& block) {
      if (f->blocks.uses[k.value] == 0) return;
      if (policy == OldestPolicy::kFix) {
        if (!block.fixed()) tree.setFixed(ref, k.value, true);
      } else if (!block.hasPrior()) {
        // setBlock's lambda is instantiated for every block type of the frame: size it from b.
        tree.setBlock(ref, k.value, [&](auto& b) {
          using Block = std::remove_reference_t<decltype(b)>;
          static_cast<void>(b.setPrior(b.value(), Block::Covariance::Identity() * (prior_sigma * prior_sigma)));
        }, tree::Event::Type::kBlockPrior);
      }
    });
  }
  // Before keyframe `mid` leaves from inside the chain: each pair of motion factors prev → mid →
  // next of one kind becomes one prev → next factor (motion::join; the second buffer moved to the
  // first's calibration guess c̄ to first order when they differ), on a new feature of the second
  // one's capture, so the chain stays connected. Returns how many pairs were joined; a pair that
  // cannot be (not consecutive) is counted in `unjoined` and goes with `mid` as before.
  template <class TreeT>
  static std::size_t joinMotionAround(TreeT& tree, tree::Handle<typename TreeT::FrameT> mid, std::size_t& unjoined) {
    const auto* m = tree.frame(mid);
    if (!m) return 0;
    const tree::NodeRef mid_ref = TreeT::ref(mid);
    std::size_t joined = 0;
    const std::vector<tree::NodeRef> around = m->constrained_by;  // the tree changes below
    meta::forEach<typename TreeT::FactorKinds>([&](auto kind) {
      using F = typename decltype(kind)::type;
      if constexpr (requires(const F& f) { f.factor().motion(); }) {
        using FactorT = typename TreeT::template FactorT<F>;
        constexpr std::size_t kI = kFirstFramePlaceAt<F, 0>, kJ = kFirstFramePlaceAt<F, 1>;
        const FactorT* in = nullptr;   // prev → mid
        const FactorT* out = nullptr;  // mid → next
        for (const tree::NodeRef& r : around) {
          if (r.kind != tree::NodeKind::kFactor || r.type != TreeT::template kFactorIndex<F>) continue;
          const FactorT* f = tree.factor(r.template as<FactorT>());
          if (!f) continue;
          if (f->owner[kJ] == mid_ref) in = f;
          if (f->owner[kI] == mid_ref) out = f;
        }
        if (!in || !out) return;
        const auto& model = in->factor.factor().model();
        using Model = std::remove_cvref_t<decltype(model)>;
        motion::PreintegratedMotion<Model> a = in->factor.factor().motion(), b = out->factor.factor().motion(), ab;
        if (b.calib != a.calib) {
          b.delta = b.corrected(a.calib);
          b.calib = a.calib;
        }
        const auto* out_feat = tree.feature(out->feature);
        if (!out_feat || motion::join(model, a, b, ab) != motion::Status::kOk) {
          ++unjoined;
          return;
        }
        const motion::MotionFactor<Model> mf(model, ab);
        if (!mf.valid()) {
          ++unjoined;
          return;
        }
        tree::Links<F, typename TreeT::FrameT> links;
        links.frames = {in->owner[kI].template as<typename TreeT::FrameT>(), out->owner[kJ].template as<typename TreeT::FrameT>()};
        if constexpr (kHasCaptureBlockAt<F, 0>) links.captures[0] = in->owner[kFirstCapturePlaceAt<F, 0>];
        if constexpr (kHasCaptureBlockAt<F, 1>) links.captures[1] = out->owner[kFirstCapturePlaceAt<F, 1>];
        const tree::NodeRef cap = out_feat->capture;
        const tree::Loss loss = out->loss;
        const auto feat = tree.addFeature(cap, ab.delta.minus(Model::Delta::identity()), ab.covariance);
        bool made = false;
        meta::withIndex<TreeT::kNumSensors>(cap.type, [&](auto s) {  // the sensor whose processor made `out`
          if constexpr (meta::Contains<F, detail::SensorFactors<typename TreeT::template SensorT<decltype(s)::value>>>)
            made = static_cast<bool>(tree.template addFactor<decltype(s)::value>(feat, F(mf), links, loss));
        });
        if (!made) {
          tree.remove(TreeT::ref(feat));
          ++unjoined;
          return;
        }
        tree.withCapture(cap, [&](auto& c) {  // what print() shows of the capture's motion
          c.motion.delta = ab.delta.minus(Model::Delta::identity());
          c.motion.calib = ab.calib;
        });
        ++joined;
      }
    });
    return joined;
  }

  // The landmarks that some factor constrains now: the candidates for removeOrphanedLandmarks.
  template <class TreeT>
  static void constrainedLandmarks(TreeT& tree, std::vector<tree::NodeRef>& out) {
    out.clear();
    meta::forEach<typename TreeT::LandmarkKinds>([&](auto t) {
      tree.template landmarks<typename decltype(t)::type>().forEach([&](auto h, const auto& n) {
        if (!n.constrained_by.empty()) out.push_back(TreeT::ref(h));
      });
    });
  }
  // Of `before` (constrainedLandmarks before keyframes left), those no factor constrains any more
  // and that carry no information of their own. A landmark never observed yet (an initial map)
  // stays, and so does one with a fixed block or a prior (a known map): removing it would make a
  // later sighting create a new, estimated landmark — localization silently turned into SLAM.
  template <class TreeT>
  static void removeOrphanedLandmarks(TreeT& tree, const std::vector<tree::NodeRef>& before) {
    for (const tree::NodeRef& r : before) {
      bool orphaned = false;
      tree.withLandmark(r, [&](const auto& n) {
        bool own_information = false;
        n.blocks.forEach([&](auto, auto, const auto& block) { own_information |= block.fixed() || block.hasPrior(); });
        orphaned = n.constrained_by.empty() && !own_information;
      });
      if (orphaned) tree.remove(r);
    }
  }
};
}  // namespace detail

struct SlidingWindow : detail::WindowCounts {
  static constexpr bool kIsTreeManager = true;
  struct Params {
    std::size_t window = 10;                   // keyframes kept (≥ 2)
    OldestPolicy oldest = OldestPolicy::kFix;  // what the new oldest keyframe gets
    double prior_sigma = 0.01;                 // per tangent coordinate, for kPrior
    bool remove_orphan_landmarks = true;
  };
  SlidingWindow() = default;
  explicit SlidingWindow(const Params& p) : params(detail::checkedWindow(p)) {}  // std::invalid_argument (windowProblem)

  template <class TreeT>
  void keyframeAdded(TreeT& tree) {
    const std::size_t keep = params.window;
    OldestPolicy anchor = params.oldest;
    if (tree.numFrames() > keep) {
      if (params.remove_orphan_landmarks) detail::WindowCommon::constrainedLandmarks(tree, constrained_);
      anchor = detail::WindowCommon::removeOldest(tree, keep, params.oldest, *this);
      if (params.remove_orphan_landmarks) detail::WindowCommon::removeOrphanedLandmarks(tree, constrained_);
    }
    detail::WindowCommon::anchorOldest(tree, anchor, params.prior_sigma);
  }

  Params params{};
  using Factors = meta::TypeList<MarginalPrior>;  // the tree holds marginalization priors

 private:
  std::vector<tree::NodeRef> constrained_;  // before a slide; its capacity is kept
};

struct DualRateWindow : detail::WindowCounts {
  static constexpr bool kIsTreeManager = true;
  struct Params {
    std::size_t window = 20;  // keyframes kept in all
    std::size_t recent = 5;   // newest keyframes kept dense
    std::size_t rate = 3;     // older than those: one keyframe in `rate` is kept
    OldestPolicy oldest = OldestPolicy::kFix;
    double prior_sigma = 0.01;
    bool remove_orphan_landmarks = true;
  };
  DualRateWindow() = default;
  explicit DualRateWindow(const Params& p) : params(detail::checkedWindow(p)) {}

  template <class TreeT>
  void keyframeAdded(TreeT& tree) {
    ++count_;
    if (params.remove_orphan_landmarks) detail::WindowCommon::constrainedLandmarks(tree, constrained_);
    // The keyframe that just left the dense part is kept only every `rate`-th time.
    const auto& traj = tree.trajectory();
    if (params.rate > 1 && traj.size() > params.recent) {
      auto it = std::prev(traj.end(), static_cast<std::ptrdiff_t>(params.recent + 1));
      if (count_ % params.rate != 0 && it != traj.begin()) {
        const auto thinned = it->second;
        joined_total += detail::WindowCommon::joinMotionAround(tree, thinned, unjoined_total);
        tree.remove(TreeT::ref(thinned));
        ++removed_total;
      }
    }
    const OldestPolicy anchor =
        detail::WindowCommon::removeOldest(tree, params.window, params.oldest, *this);
    if (params.remove_orphan_landmarks) detail::WindowCommon::removeOrphanedLandmarks(tree, constrained_);
    detail::WindowCommon::anchorOldest(tree, anchor, params.prior_sigma);
  }

  Params params{};
  using Factors = meta::TypeList<MarginalPrior>;
  std::size_t joined_total = 0;    // motion factor pairs joined around a thinned keyframe
  std::size_t unjoined_total = 0;  // pairs that could not be joined: removed with the keyframe

 private:
  std::size_t count_ = 0;
  std::vector<tree::NodeRef> constrained_;
};

}  // namespace wolfpack
