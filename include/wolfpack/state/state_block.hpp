// wolfpack/state/state_block.hpp — StateBlock<G>: one estimated quantity, stored where the solver
// can point at it.
//
// What it is for
// --------------
// A state block holds the value of one key of one frame, sensor or landmark (a position, an
// orientation, a bias …) as the `kAmbientDim` coefficients of its Lie group G, contiguous, at an
// address that never changes: `data()` is what a solver registers as its parameter block and
// updates in place. Beside the value: a `fixed()` flag (the solver keeps the block constant) and an
// optional prior (a mean in G and a tangent covariance) that a prior factor turns into a residual
// `Σ^{-1/2} (x ⊖ mean)`.
//
// Minimal use
// -----------
//   StateBlock<lie::SO3d> R_w_b;                        // identity, estimated, no prior
//   R_w_b.plus(Eigen::Vector3d(0, 0, 0.1));             // R ← R ⊕ τ = R·Exp(τ), in place
//   lie::SO3d R = R_w_b.value();                        // a copy
//   lie::Map<lie::SO3d> m = R_w_b.map();                // a view of the same storage
//   solver.addParameterBlock(R_w_b.data(), R_w_b.kAmbientDim);
//   if (R_w_b.setPrior(lie::SO3d::identity(), 0.01 * Eigen::Matrix3d::Identity()) != PriorStatus::kOk) return;
//   R_w_b.fix();
//
// Invariants
// ----------
//   * The storage always holds a valid element of G (value set through the group: setValue, plus,
//     map assignment). `data()` is the same pointer for the block's whole life: the block can be
//     neither copied nor moved (a copy would be a second parameter block with the same values).
//   * `plus(τ)` is the right ⊕ of G: X ← X·Exp(τ); `minus(Y)` is X ⊖ Y = Log(Y⁻¹·X).
//   * A prior's covariance is kTangentDim × kTangentDim, finite, symmetric (to 1e-9 relative) and
//     positive definite; `setPrior` refuses anything else and leaves the previous prior in place.
//   * Embedded-safe: no allocation, no exceptions; failures are a [[nodiscard]] PriorStatus.
//
// WARNING
// -------
//   * `plus()` and `setValue()` ignore `fixed()`: the flag tells the solver what to leave alone, it is
//     not a write lock.
//   * Whoever writes `data()` directly (the solver, through its manifold) must keep the element valid
//     (a unit quaternion for SO3); StateBlock never renormalizes.
//   * `StateBlock` is not copyable or movable: keep blocks in node-based storage (a frame object, a
//     std::deque, a std::list), not in a std::vector that reallocates. Copy values with `value()`.
#pragma once

#include <Eigen/Core>

#include <optional>
#include <type_traits>

#include "wolfpack/lie/detail/cholesky.hpp"
#include "wolfpack/lie/map.hpp"

namespace wolfpack {

// The outcome of StateBlock::setPrior.
enum class [[nodiscard]] PriorStatus {
  kOk,
  kNotFinite,            // the mean's coefficients or the covariance hold NaN or inf
  kNotSymmetric,         // |Σ - Σᵀ| > 1e-9 · max|Σ|
  kNotPositiveDefinite,  // the Cholesky factorization of Σ fails
};

// LieGroupType<G>: G has the sizes, types and operations of a wolfpack::lie group that StateBlock uses.
template <class G>
concept LieGroupType = requires(const G& g, const typename G::Tangent& tau) {
  G::kTangentDim;
  G::kAmbientDim;
  typename G::Scalar;
  typename G::Coeffs;
  { G::identity() } -> std::convertible_to<G>;
  { g.plus(tau) } -> std::convertible_to<G>;
  { g.minus(g) } -> std::convertible_to<typename G::Tangent>;
  g.coeffs();
};

namespace detail {
template <class G>
struct StateBlockCheck {
  static_assert(LieGroupType<G>,
                "wolfpack::StateBlock<G>: G must be a wolfpack::lie group value type (lie::SO3d, lie::Rn<double, "
                "3>, …), not a Map nor an Eigen vector");
  static constexpr bool value = true;
};
}  // namespace detail

template <class G>
class StateBlock {
  static_assert(detail::StateBlockCheck<G>::value);

 public:
  using Group = G;
  using Scalar = typename G::Scalar;
  static constexpr int kTangentDim = G::kTangentDim;
  static constexpr int kAmbientDim = G::kAmbientDim;
  using Tangent = Eigen::Matrix<Scalar, kTangentDim, 1>;
  using Coeffs = Eigen::Matrix<Scalar, kAmbientDim, 1>;
  using Covariance = Eigen::Matrix<Scalar, kTangentDim, kTangentDim>;

  struct Prior {
    G mean;
    Covariance covariance;
  };

  // The identity, estimated, without prior.
  StateBlock() : coeffs_(G::identity().coeffs()) {}
  explicit StateBlock(const G& value) : coeffs_(value.coeffs()) {}

  StateBlock(const StateBlock&) = delete;
  StateBlock& operator=(const StateBlock&) = delete;
  StateBlock(StateBlock&&) = delete;
  StateBlock& operator=(StateBlock&&) = delete;
  ~StateBlock() = default;

  // --- value ----------------------------------------------------------------------------------
  [[nodiscard]] G value() const { return static_cast<G>(map()); }
  [[nodiscard]] lie::Map<G> map() { return lie::Map<G>(coeffs_.data()); }
  [[nodiscard]] lie::Map<const G> map() const { return lie::Map<const G>(coeffs_.data()); }
  void setValue(const G& value) { coeffs_ = value.coeffs(); }

  // The parameter block: kAmbientDim contiguous scalars, in G::coeffs() order, at a fixed address.
  [[nodiscard]] Scalar* data() noexcept { return coeffs_.data(); }
  [[nodiscard]] const Scalar* data() const noexcept { return coeffs_.data(); }
  [[nodiscard]] const Coeffs& coeffs() const noexcept { return coeffs_; }

  // X ← X ⊕ τ (right plus), in place.
  void plus(const Tangent& tau) { map() += tau; }
  // X ⊖ other = Log(other⁻¹ · X).
  [[nodiscard]] Tangent minus(const G& other) const { return map().minus(other); }
  [[nodiscard]] Tangent minus(const StateBlock& other) const { return map().minus(other.value()); }

  // --- fixed flag -----------------------------------------------------------------------------
  [[nodiscard]] bool fixed() const noexcept { return fixed_; }
  void setFixed(bool fixed) noexcept { fixed_ = fixed; }
  void fix() noexcept { fixed_ = true; }
  void unfix() noexcept { fixed_ = false; }

  // --- prior ----------------------------------------------------------------------------------
  [[nodiscard]] bool hasPrior() const noexcept { return prior_.has_value(); }
  [[nodiscard]] const std::optional<Prior>& prior() const noexcept { return prior_; }
  PriorStatus setPrior(const G& mean, const Covariance& covariance) {
    const PriorStatus status = checkCovariance(mean, covariance);
    if (status == PriorStatus::kOk) prior_ = Prior{mean, covariance};
    return status;
  }
  void clearPrior() noexcept { prior_.reset(); }

 private:
  static PriorStatus checkCovariance(const G& mean, const Covariance& covariance) {
    if (!mean.coeffs().allFinite() || !covariance.allFinite()) return PriorStatus::kNotFinite;
    const Scalar scale = covariance.cwiseAbs().maxCoeff();
    if ((covariance - covariance.transpose()).cwiseAbs().maxCoeff() > Scalar(1e-9) * scale)
      return PriorStatus::kNotSymmetric;
    Covariance L;  // plain loops, not Eigen::LLT: one heavy instantiation per block size (cholesky.hpp)
    if (!lie::detail::lowerCholesky(covariance, L)) return PriorStatus::kNotPositiveDefinite;
    return PriorStatus::kOk;
  }

  Coeffs coeffs_;
  bool fixed_ = false;
  std::optional<Prior> prior_;
};

}  // namespace wolfpack
