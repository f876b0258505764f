#include <catch2/catch.hpp>

#include <string>
#include <string_view>
#include <type_traits>

#include "wolfpack/meta/fixed_string.hpp"

namespace {
using wolfpack::meta::FixedString;
using wolfpack::meta::TypeList;
namespace meta = wolfpack::meta;

template <FixedString Name>
struct Sensor {
  static constexpr auto kName = Name;
};
struct Unnamed {};

// Deduction, size, view.
static_assert(std::is_same_v<decltype(FixedString("imu")), FixedString<3>>);
static_assert(FixedString("imu").size() == 3);
static_assert(FixedString("").empty());
static_assert(FixedString("imu").view() == std::string_view("imu"));

// As a template argument: same content, same type.
static_assert(std::is_same_v<Sensor<"imu">, Sensor<"imu">>);
static_assert(!std::is_same_v<Sensor<"imu">, Sensor<"gnss">>);
static_assert(Sensor<"imu">::kName == "imu");

// Comparisons across sizes and with string_view.
static_assert(FixedString("abc") == FixedString("abc"));
static_assert(FixedString("abc") != FixedString("abcd"));
static_assert(FixedString("abc") < FixedString("abd"));
static_assert(FixedString("ab") < FixedString("abc"));
static_assert(FixedString("b") > FixedString("abc"));
static_assert(FixedString("abc") == std::string_view("abc"));
static_assert(std::string_view("abc") == FixedString("abc"));  // reversed candidate
static_assert(FixedString("abc") != std::string_view("ab"));

// Uniqueness.
static_assert(meta::UniqueNames<>);
static_assert(meta::UniqueNames<"imu">);
static_assert(meta::UniqueNames<"imu", "gnss", "odom">);
static_assert(!meta::UniqueNames<"imu", "gnss", "imu">);
static_assert(meta::NamesUnique<TypeList<Sensor<"imu">, Sensor<"gnss">>>);
static_assert(!meta::NamesUnique<TypeList<Sensor<"imu">, Sensor<"gnss">, Sensor<"imu">>>);
static_assert(meta::NamesUnique<TypeList<>>);

// Named concept and lookup by name.
static_assert(meta::Named<Sensor<"x">>);
static_assert(!meta::Named<Unnamed>);
using Sensors = TypeList<Sensor<"imu">, Sensor<"gnss">, Sensor<"odom">>;
static_assert(meta::IndexOfName<"odom", Sensors> == 2);
static_assert(meta::ContainsName<"gnss", Sensors>);
static_assert(!meta::ContainsName<"lidar", Sensors>);
static_assert(std::is_same_v<meta::AtName<"gnss", Sensors>, Sensor<"gnss">>);

std::string describe(std::string_view s) { return "name=" + std::string(s); }
}  // namespace

TEST_CASE("meta::FixedString views its characters at run time", "[meta][fixed_string]") {
  constexpr FixedString name("acc_noise");
  CHECK(name.view() == "acc_noise");
  CHECK(name.size() == 9);
  CHECK(std::string(name.c_str()) == "acc_noise");
  CHECK(describe(name) == "name=acc_noise");  // converts to std::string_view
}

TEST_CASE("meta::FixedString compares by content", "[meta][fixed_string]") {
  constexpr FixedString a("imu");
  constexpr FixedString b("imu");
  constexpr FixedString c("gnss");
  CHECK(a == b);
  CHECK_FALSE(a == c);
  CHECK(c < a);
  CHECK((a <=> b) == std::strong_ordering::equal);
  CHECK(a == std::string_view("imu"));
}

TEST_CASE("meta::FixedString names a template instance; lookup by name finds it", "[meta][fixed_string]") {
  CHECK(Sensor<"gnss">::kName.view() == "gnss");
  CHECK(meta::IndexOfName<"imu", Sensors> == 0);
  CHECK(meta::AtName<"odom", Sensors>::kName == "odom");
}
