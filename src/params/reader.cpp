// The compiled half of params::Reader (params/reader.hpp): everything that touches the JSON document.
// wolfpack::json compiles it once, so that a TU reading a Problem's parameters does not include or
// instantiate nlohmann-json.
#include "wolfpack/params/reader.hpp"

#include <algorithm>
#include <map>
#include <set>

#include <nlohmann/json.hpp>

#include "wolfpack/params/load.hpp"

namespace wolfpack::params {

namespace detail {

struct Session {
  explicit Session(nlohmann::json doc) : document(std::move(doc)) {}
  struct Opened {
    const nlohmann::json* node = nullptr;
    std::set<std::string, std::less<>> known;
  };
  nlohmann::json document;
  std::map<std::string, Opened, std::less<>> opened;  // by JSON pointer

  Opened& open(const std::string& path, const nlohmann::json* node) {
    Opened& o = opened[path];
    o.node = node;
    return o;
  }
};

namespace {

// A key as error messages show it: whole up to 60 bytes, else its start and its length (a 2 MB
// misspelled key was echoed whole).
std::string shownKey(std::string_view key) {
  constexpr std::size_t kMax = 60;
  if (key.size() <= kMax) return std::string(key);
  return std::string(key.substr(0, 40)) + "... (" + std::to_string(key.size()) + " bytes)";
}

// Writes compact JSON text of j into out until out holds `budget` characters. Recursion ends with
// the budget (each level writes at least one character), so a value nested 100000 deep costs what a
// short one does; json::dump() recursed through all of it and overflowed the stack.
void dumpUpTo(const nlohmann::json& j, std::string& out, std::size_t budget) {
  if (out.size() >= budget) return;
  if (j.is_object() || j.is_array()) {
    out += j.is_object() ? '{' : '[';
    bool first = true;
    for (const auto& item : j.items()) {
      if (out.size() >= budget) return;
      if (!first) out += ',';
      first = false;
      if (j.is_object()) out += nlohmann::json(shownKey(item.key())).dump() + ':';
      dumpUpTo(item.value(), out, budget);
    }
    out += j.is_object() ? '}' : ']';
  } else {
    out += j.dump();  // a scalar: a string's dump is as long as the string, cut below
  }
}

// Compact JSON text of a value, shortened for messages.
std::string shortDump(const nlohmann::json& j) {
  constexpr std::size_t kMax = 60;
  std::string text;
  dumpUpTo(j, text, kMax + 1);
  if (text.size() > kMax) text = text.substr(0, kMax - 3) + "...";
  return text;
}

// Optimal-string-alignment distance: Levenshtein plus adjacent transpositions ("nosie" → "noise" is 1).
std::size_t editDistance(std::string_view a, std::string_view b) {
  const std::size_t n = a.size();
  const std::size_t m = b.size();
  std::vector<std::size_t> d((n + 1) * (m + 1));
  auto at = [&](std::size_t i, std::size_t j) -> std::size_t& { return d[i * (m + 1) + j]; };
  for (std::size_t i = 0; i <= n; ++i) at(i, 0) = i;
  for (std::size_t j = 0; j <= m; ++j) at(0, j) = j;
  for (std::size_t i = 1; i <= n; ++i) {
    for (std::size_t j = 1; j <= m; ++j) {
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      at(i, j) = std::min({at(i - 1, j) + 1, at(i, j - 1) + 1, at(i - 1, j - 1) + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        at(i, j) = std::min(at(i, j), at(i - 2, j - 2) + 1);
    }
  }
  return at(n, m);
}

// The known key nearest to `key`, if it is near enough to be a plausible typo.
std::optional<std::string> nearestKey(std::string_view key, const std::set<std::string, std::less<>>& known) {
  const std::size_t limit = key.size() <= 3 ? 1 : key.size() <= 8 ? 2 : 3;
  std::optional<std::string> best;
  std::size_t bestDistance = limit + 1;
  for (const std::string& k : known) {
    // The distance is at least the length difference: skip what cannot be near before paying
    // |key|·|k| (a 2 MB key cost 690 MB and 35 s).
    const std::size_t gap = key.size() > k.size() ? key.size() - k.size() : k.size() - key.size();
    if (gap >= bestDistance) continue;
    const std::size_t dist = editDistance(key, k);
    if (dist < bestDistance) {
      bestDistance = dist;
      best = k;
    }
  }
  return best;
}

std::string unknownKeyRule(const std::string& key, const std::set<std::string, std::less<>>& known) {
  if (known.empty()) return "unknown key, nothing is read here";
  if (auto near = nearestKey(key, known)) return "unknown key, did you mean \"" + *near + "\"?";
  std::string rule = "unknown key, expected one of ";
  bool first = true;
  for (const std::string& k : known) {
    if (!first) rule += ", ";
    rule += '"' + k + '"';
    first = false;
  }
  return rule;
}

}  // namespace

std::string jsonNumberText(double v) { return nlohmann::json(v).dump(); }
std::string jsonNumberText(std::int64_t v) { return nlohmann::json(v).dump(); }
std::string jsonNumberText(std::uint64_t v) { return nlohmann::json(v).dump(); }
std::string jsonStringText(std::string_view v) { return nlohmann::json(v).dump(); }

}  // namespace detail

std::string Error::format(ErrorKind kind, std::string_view where, std::string_view rule, std::string_view value) {
  std::string message;
  message.reserve(errorId(kind).size() + where.size() + rule.size() + value.size() + 12);
  message += '[';
  message += errorId(kind);
  message += "] ";
  message += where.empty() ? std::string_view("/") : where;
  message += ": ";
  message += rule;
  if (!value.empty()) {
    message += ", got ";
    message += value;
  }
  return message;
}

Reader::Reader(nlohmann::json document)
    : session_(std::make_shared<detail::Session>(std::move(document))), node_(&session_->document) {}

Reader Reader::fromFile(const std::filesystem::path& path) { return Reader(load(path)); }
Reader Reader::fromText(std::string_view text, const std::string& source) { return Reader(parse(text, source)); }

std::optional<Reader> Reader::optionalMember(std::string_view key) const {
  openObject();
  session_->opened[path_].known.emplace(key);
  const auto it = node_->find(key);
  if (it == node_->end()) return std::nullopt;
  return Reader(session_, &*it, path_ + "/" + detail::escapePointerToken(key));
}

Reader Reader::at(std::string_view key) const {
  std::optional<Reader> value = optionalMember(key);
  if (!value) throw Error(ErrorKind::Missing, path_ + "/" + detail::escapePointerToken(key), "required key is missing");
  return std::move(*value);
}

bool Reader::ask(std::string_view key) const { return optionalMember(key).has_value(); }
void Reader::require(std::string_view key) const { static_cast<void>(at(key)); }

Reader Reader::child(std::string_view key) const {
  Reader r = at(key);
  r.openObject();
  return r;
}

std::optional<Reader> Reader::optionalChild(std::string_view key) const {
  std::optional<Reader> r = optionalMember(key);
  if (r) r->openObject();
  return r;
}

std::vector<Reader> Reader::children(std::string_view key) const {
  const Reader array = at(key);
  const std::size_t n = array.arraySize();
  std::vector<Reader> out;
  out.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    out.push_back(array.element(i));
    out.back().openObject();
  }
  return out;
}

Reader Reader::element(std::size_t i) const {
  expectArray();
  if (i >= node_->size())
    throw Error(ErrorKind::Type, path_, "must have more than " + std::to_string(i) + " elements",
                std::to_string(node_->size()));
  return Reader(session_, &(*node_)[i], path_ + "/" + std::to_string(i));
}

bool Reader::has(std::string_view key) const { return node_->is_object() && node_->find(key) != node_->end(); }

std::vector<std::string> Reader::keys() const {
  std::vector<std::string> out;
  if (node_->is_object())
    for (const auto& item : node_->items()) out.push_back(item.key());
  return out;
}

std::string Reader::shortText() const { return detail::shortDump(*node_); }

void Reader::finish() const {
  for (const auto& [objectPath, opened] : session_->opened) {
    const bool inside = objectPath == path_ || (objectPath.size() > path_.size() &&
                                                 objectPath.compare(0, path_.size(), path_) == 0 &&
                                                 objectPath[path_.size()] == '/');
    if (!inside) continue;
    for (const auto& item : opened.node->items()) {
      if (opened.known.find(item.key()) != opened.known.end()) continue;
      throw Error(ErrorKind::UnknownKey, objectPath + "/" + detail::escapePointerToken(detail::shownKey(item.key())),
                  detail::unknownKeyRule(item.key(), opened.known));
    }
  }
}

void Reader::failType(std::string rule) const { throw Error(ErrorKind::Type, path_, std::move(rule), shortText()); }
void Reader::failRange(std::string rule) const { throw Error(ErrorKind::Range, path_, std::move(rule), shortText()); }

void Reader::expectObject() const {
  if (!node_->is_object()) failType("must be an object");
}
void Reader::expectArray() const {
  if (!node_->is_array()) failType("must be an array");
}
void Reader::expectArraySize(std::size_t n, std::string_view what) const {
  expectArray();
  if (node_->size() != n)
    throw Error(ErrorKind::Type, path_, "must have " + std::to_string(n) + " " + std::string(what),
                std::to_string(node_->size()));
}
std::size_t Reader::arraySize() const {
  expectArray();
  return node_->size();
}
void Reader::openObject() const {
  expectObject();
  session_->open(path_, node_);
}

bool Reader::boolean() const {
  if (!node_->is_boolean()) failType("must be a boolean");
  return node_->get<bool>();
}
detail::Integer Reader::integer() const {
  if (!node_->is_number_integer()) failType("must be an integer");  // also true for unsigned
  detail::Integer out;
  out.is_unsigned = node_->is_number_unsigned();
  if (out.is_unsigned) {
    out.u = node_->get<std::uint64_t>();
  } else {
    out.i = node_->get<std::int64_t>();
  }
  return out;
}
double Reader::number() const {
  if (!node_->is_number()) failType("must be a number");
  return node_->get<double>();
}
std::string Reader::string() const {
  if (!node_->is_string()) failType("must be a string");
  return node_->get<std::string>();
}

nlohmann::json Decoder<nlohmann::json>::decode(const Reader& node) { return node.json(); }

}  // namespace wolfpack::params
