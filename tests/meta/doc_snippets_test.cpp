// The meta/ headers' "Minimal use" blocks, compiled and run: the text between the markers is the
// header's (cmake/check_doc_snippets.cmake compares them), the checks after it say what it promises.
#include <wolfpack/meta/fixed_string.hpp>
#include <wolfpack/meta/type_list.hpp>

#include <catch2/catch.hpp>

#include <string>
#include <vector>

namespace meta_docs {
using namespace wolfpack;

// doc-snippet: include/wolfpack/meta/fixed_string.hpp
template <meta::FixedString Name> struct Sensor { static constexpr auto kName = Name; };
using Imu = Sensor<"imu">;
static_assert(Imu::kName == "imu" && Imu::kName.size() == 3);
static_assert(meta::UniqueNames<"imu", "gnss">);
using Sensors = meta::TypeList<Sensor<"imu">, Sensor<"gnss">>;
static_assert(meta::NamesUnique<Sensors> && meta::IndexOfName<"gnss", Sensors> == 1);
// doc-snippet-end

struct P {
  static constexpr const char* kName = "P";
};
struct O {
  static constexpr const char* kName = "O";
};
struct V {
  static constexpr const char* kName = "V";
};
std::vector<std::string> used;
template <class K>
void use() {
  used.emplace_back(K::kName);
}

}  // namespace meta_docs

TEST_CASE("doc snippet: meta/type_list.hpp", "[meta][docs]") {
  using namespace meta_docs;
  used.clear();
  // doc-snippet: include/wolfpack/meta/type_list.hpp
  using Keys = meta::TypeList<P, O>;
  using More = meta::Union<Keys, meta::TypeList<O, V>>;        // TypeList<P, O, V>
  static_assert(meta::IndexOf<V, More> == 2);
  meta::forEach<More>([](auto t) { using K = typename decltype(t)::type; use<K>(); });
  // doc-snippet-end
  CHECK(used == std::vector<std::string>{"P", "O", "V"});
}
