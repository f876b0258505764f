// wolfpack/problem/composition.hpp — what a Problem type is made of, derived and checked at compile time.
//
// What: the vocabulary a Problem is written in, and Composition<Space, Parts...>, which derives from
// the parts everything the tree needs and refuses a misuse with a message that says what is wrong and
// how to fix it:
//   * Sensor<"name", SensorPolicy, Processors...> — a named sensor and the processors of its data;
//   * a sensor policy declares its parameter blocks: `using StaticKeys` (one block in the sensor, e.g.
//     extrinsics) and `using DynamicKeys` (one block per capture, e.g. the IMU bias);
//   * a processor policy declares `using FrameKeys` (the keys its factors use on frames), `using
//     Factors` and `using Landmarks` (the factor and landmark types it creates);
//   * a factor type declares `kResidualDim` and `using Blocks`, the places of its state blocks:
//     FrameBlock<Key, I> (key of the I-th frame the factor links), CaptureBlock<Key, I> (a dynamic
//     sensor parameter held by the capture at frame I), SensorBlock<Key> (a static sensor parameter)
//     and LandmarkBlock<Landmark, Key>.
// Derived: Sensors, Processors, FrameKeys (the union over processors: what a frame can carry),
// FactorKinds, LandmarkKinds.
//
// Minimal use:
//   using C = Composition<Space3d, Sensor<"imu", ImuSensor, ImuProcessor>, Sensor<"gnss", GnssSensor, GnssFixProcessor>>;
//   static_assert(meta::Contains<key::V, C::FrameKeys>);
//   constexpr std::size_t gnss = C::kSensorIndex<"gnss">;
//
// Invariants (each checked by a static_assert that starts with the signature): sensor names are unique;
// every part is a Sensor<…>; every policy has the declarations above; every FrameBlock key is in its
// processor's FrameKeys; every SensorBlock key is in its sensor's StaticKeys and every CaptureBlock key
// in its DynamicKeys; every LandmarkBlock names a landmark its processor declares.
//
// WARNING
//  * The checks run when Composition<…> is instantiated (a Problem instantiates it): a `using` alias
//    alone checks nothing.
#pragma once

#include <wolfpack/factor/factor.hpp>
#include <wolfpack/meta/fixed_string.hpp>
#include <wolfpack/meta/type_list.hpp>
#include <wolfpack/state/state_key.hpp>

#include <cstddef>
#include <type_traits>

namespace wolfpack {

// --- the parts ------------------------------------------------------------------------------------

template <meta::FixedString Name, class SensorPolicy, class... Processors>
struct Sensor {
  static constexpr meta::FixedString kName = Name;
  using Policy = SensorPolicy;
  using ProcessorList = meta::TypeList<Processors...>;
};

namespace detail {
template <class T>
struct IsSensorImpl : std::false_type {};
template <meta::FixedString Name, class Policy, class... Processors>
struct IsSensorImpl<Sensor<Name, Policy, Processors...>> : std::true_type {};

template <class L>
struct AllStateKeys;  // an error here means a key list is not a meta::TypeList
template <class... Ks>
struct AllStateKeys<meta::TypeList<Ks...>> : std::bool_constant<(StateKey<Ks> && ...)> {};
}  // namespace detail

template <class T>
concept SensorEntry = detail::IsSensorImpl<T>::value;

template <class S>
concept SensorPolicy = requires {
  typename S::StaticKeys;
  typename S::DynamicKeys;
} && meta::IsTypeList<typename S::StaticKeys> && meta::IsTypeList<typename S::DynamicKeys> &&
                       detail::AllStateKeys<typename S::StaticKeys>::value &&
                       detail::AllStateKeys<typename S::DynamicKeys>::value;

template <class P>
concept ProcessorPolicy = requires {
  typename P::FrameKeys;
  typename P::Factors;
  typename P::Landmarks;
} && meta::IsTypeList<typename P::FrameKeys> && meta::IsTypeList<typename P::Factors> &&
                          meta::IsTypeList<typename P::Landmarks> &&
                          detail::AllStateKeys<typename P::FrameKeys>::value;

template <class F>
concept FactorPolicy = requires {
  typename F::Blocks;
  F::kResidualDim;
} && meta::IsTypeList<typename F::Blocks> && (F::kResidualDim > 0);

// --- the checks, one helper per element so that g++ names the offending type ---------------------

namespace detail {

template <class Block, class Sensor, class Processor>
struct CheckBlock {  // an error here means a Blocks element is not FrameBlock/CaptureBlock/SensorBlock/LandmarkBlock
  static_assert(sizeof(Block) == 0,
                "wolfpack::Problem<Space, Parts...>: a factor's Blocks lists something that is not a "
                "FrameBlock<Key, I>, CaptureBlock<Key, I>, SensorBlock<Key> or LandmarkBlock<Landmark, Key>");
};
template <class Key, std::size_t I, class Sensor, class Processor>
struct CheckBlock<FrameBlock<Key, I>, Sensor, Processor> {
  static_assert(meta::Contains<Key, typename Processor::FrameKeys>,
                "wolfpack::Problem<Space, Parts...>: a factor uses FrameBlock<Key, I> but its processor does not "
                "list Key in its FrameKeys; add the key to the processor's `using FrameKeys`");
};
template <class Key, std::size_t I, class Sensor, class Processor>
struct CheckBlock<CaptureBlock<Key, I>, Sensor, Processor> {
  static_assert(meta::Contains<Key, typename Sensor::Policy::DynamicKeys>,
                "wolfpack::Problem<Space, Parts...>: a factor uses CaptureBlock<Key, I> but its sensor policy "
                "does not list Key in its DynamicKeys; declare the dynamic parameter in the sensor policy");
};
template <class Key, class Sensor, class Processor>
struct CheckBlock<SensorBlock<Key>, Sensor, Processor> {
  static_assert(meta::Contains<Key, typename Sensor::Policy::StaticKeys>,
                "wolfpack::Problem<Space, Parts...>: a factor uses SensorBlock<Key> but its sensor policy does "
                "not list Key in its StaticKeys; declare the static parameter in the sensor policy");
};
template <class Landmark, class Key, class Sensor, class Processor>
struct CheckBlock<LandmarkBlock<Landmark, Key>, Sensor, Processor> {
  static_assert(meta::Contains<Landmark, typename Processor::Landmarks>,
                "wolfpack::Problem<Space, Parts...>: a factor uses LandmarkBlock<Landmark, Key> but its "
                "processor does not list Landmark in its Landmarks; add it to the processor's `using Landmarks`");
};

template <class Factor, class Sensor, class Processor>
struct CheckFactor {
  static_assert(FactorPolicy<Factor>,
                "wolfpack::Problem<Space, Parts...>: a processor's Factors lists a type that is not a factor; "
                "a factor needs `static constexpr int kResidualDim > 0` and `using Blocks = meta::TypeList<…>`");
  template <class... Bs>
  static constexpr bool blocks(meta::TypeList<Bs...>*) {
    return (sizeof(CheckBlock<Bs, Sensor, Processor>) + ... + 0) >= 0;
  }
  static constexpr bool check() {
    if constexpr (FactorPolicy<Factor>)
      return blocks(static_cast<typename Factor::Blocks*>(nullptr));
    else
      return false;
  }
  static constexpr bool value = check();
};

template <class Processor, class Sensor>
struct CheckProcessor {
  static_assert(ProcessorPolicy<Processor>,
                "wolfpack::Problem<Space, Parts...>: a Sensor<Name, Policy, Processors...> lists a processor "
                "without `using FrameKeys`, `using Factors` and `using Landmarks` (meta::TypeList of keys, "
                "factors and landmarks)");
  template <class... Fs>
  static constexpr bool factors(meta::TypeList<Fs...>*) {
    return (CheckFactor<Fs, Sensor, Processor>::value && ...);
  }
  static constexpr bool check() {
    if constexpr (ProcessorPolicy<Processor>)
      return factors(static_cast<typename Processor::Factors*>(nullptr));
    else
      return false;
  }
  static constexpr bool value = check();
};

template <class Part>
struct CheckPart {
  static_assert(SensorEntry<Part>,
                "wolfpack::Problem<Space, Parts...>: a part is not a Sensor<\"name\", SensorPolicy, "
                "Processors...>; wrap sensors in wolfpack::Sensor");
  static constexpr bool value = true;
};

template <class SensorT>
struct CheckSensor {
  static_assert(SensorPolicy<typename SensorT::Policy>,
                "wolfpack::Problem<Space, Parts...>: a sensor policy needs `using StaticKeys` and `using "
                "DynamicKeys` (meta::TypeList of state keys, possibly empty)");
  template <class... Ps>
  static constexpr bool processors(meta::TypeList<Ps...>*) {
    return (CheckProcessor<Ps, SensorT>::value && ...);
  }
  static constexpr bool check() {
    if constexpr (SensorPolicy<typename SensorT::Policy>)
      return processors(static_cast<typename SensorT::ProcessorList*>(nullptr));
    else
      return false;
  }
  static constexpr bool value = check();
};

template <class SensorT>
using ProcessorsOf = typename SensorT::ProcessorList;
template <class P>
using FrameKeysOf = typename P::FrameKeys;
template <class P>
using FactorsOf = typename P::Factors;
template <class P>
using LandmarksOf = typename P::Landmarks;

template <template <class> class Get, class List>
struct ConcatOf;
template <template <class> class Get, class... Ts>
struct ConcatOf<Get, meta::TypeList<Ts...>> {
  using type = meta::Concat<meta::TypeList<>, Get<Ts>...>;
};

/// The factor kinds sensor SensorT's processors make.
template <class SensorT>
using SensorFactors = typename ConcatOf<FactorsOf, typename SensorT::ProcessorList>::type;

// A factor's block groups are those of its keys in the Problem's Space (a 2D plugin's factor in a
// 3D Problem is not: it would fail deep inside the tree or the solver).
template <class Space, class Factor, class Places>
struct FitsSpaceImpl : std::true_type {};
template <class Space, class Factor, class... Ps>
  requires requires { typename Factor::Groups; }
struct FitsSpaceImpl<Space, Factor, meta::TypeList<Ps...>>
    : std::is_same<typename Factor::Groups, meta::TypeList<KeyGroup<typename Ps::KeyType, Space>...>> {};
template <class Space, class Factor>
struct CheckFactorSpace {
  static_assert(FitsSpaceImpl<Space, Factor, typename Factor::Blocks>::value,
                "wolfpack::Problem<Space, Parts...>: a factor's block groups are not its keys' groups in this Space "
                "(a 2D plugin in a 3D Problem, or the reverse); compose the processors made for this Space (e.g. "
                "Odom3dProcessor, AbsolutePoseProcessor<Space3d>)");
  static constexpr bool value = true;
};
template <class Space, class List>
inline constexpr bool kFactorsFitSpace = false;
template <class Space, class... Fs>
inline constexpr bool kFactorsFitSpace<Space, meta::TypeList<Fs...>> = (CheckFactorSpace<Space, Fs>::value && ... && true);

}  // namespace detail

template <class Space, class... Parts>
struct Composition {
  static_assert((detail::CheckPart<Parts>::value && ...));
  static_assert(sizeof...(Parts) > 0, "wolfpack::Problem<Space, Parts...>: a problem needs at least one Sensor<…>");

  using SpaceType = Space;
  using Sensors = meta::TypeList<Parts...>;
  static_assert(meta::NamesUnique<Sensors>,
                "wolfpack::Problem<Space, Parts...>: two sensors have the same name; give each Sensor<\"name\", …> "
                "its own name");
  static_assert((detail::CheckSensor<Parts>::value && ...));

  using Processors = typename detail::ConcatOf<detail::ProcessorsOf, Sensors>::type;
  using FrameKeys = meta::Unique<typename detail::ConcatOf<detail::FrameKeysOf, Processors>::type>;
  using FactorKinds = meta::Unique<typename detail::ConcatOf<detail::FactorsOf, Processors>::type>;
  using LandmarkKinds = meta::Unique<typename detail::ConcatOf<detail::LandmarksOf, Processors>::type>;
  static_assert(detail::kFactorsFitSpace<Space, FactorKinds>);

  template <meta::FixedString Name>
  static constexpr std::size_t kSensorIndex = [] {
    static_assert(meta::ContainsName<Name, Sensors>,
                  "wolfpack::Problem<Space, Parts...>::process<Name>: no sensor has this name; use one of the names "
                  "given in Sensor<\"name\", …>");
    return meta::IndexOfName<Name, Sensors>;
  }();
};

/// A composition whose tree also holds the factor kinds a tree manager makes (Manager::Factors: the
/// marginalization prior of SlidingWindow and DualRateWindow), after the processors' ones.
template <class C, class ManagerFactors>
struct CompositionWith : C {
  using FactorKinds = meta::Unique<meta::Concat<typename C::FactorKinds, ManagerFactors>>;
};

}  // namespace wolfpack
