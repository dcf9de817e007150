#include "core/support/JsonReader.hpp"

#include <cctype>
#include <cmath>
#include <fstream>
#include <sstream>

namespace asmplan {

namespace {

std::string kindName(const nlohmann::json& v) {
  switch (v.type()) {
    case nlohmann::json::value_t::null: return "null";
    case nlohmann::json::value_t::object: return "an object";
    case nlohmann::json::value_t::array: return "an array";
    case nlohmann::json::value_t::string: return "a string";
    case nlohmann::json::value_t::boolean: return "a boolean";
    case nlohmann::json::value_t::number_integer:
    case nlohmann::json::value_t::number_unsigned:
    case nlohmann::json::value_t::number_float: return "a number";
    default: return "an unsupported value";
  }
}

// Turns a byte offset into 1-based line and column.
std::pair<std::size_t, std::size_t> lineColumn(const std::string& text, std::size_t offset) {
  std::size_t line = 1, col = 1;
  for (std::size_t i = 0; i < offset && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      col = 1;
    } else {
      ++col;
    }
  }
  return {line, col};
}

// What most likely went wrong where nlohmann stopped (`at`, the offending
// byte), in the words of the person who typed it, and where to point:
// a comma before a closing bracket, a key or a text value without its
// double quotes, a string not closed on its line. Empty when none fits.
std::string likelyCause(const std::string& text, const std::string& what, std::size_t& at) {
  if (at >= text.size()) return "";
  const char c = text[at];
  if (c == '}' || c == ']') {
    std::size_t k = at;
    while (k > 0 && std::isspace(static_cast<unsigned char>(text[k - 1]))) --k;
    if (k > 0 && text[k - 1] == ',') {
      at = k - 1;
      return std::string("a comma before '") + c + "': JSON allows no comma after the last item";
    }
  }
  if (what.find("control character") != std::string::npos && what.find("invalid string") != std::string::npos)
    return "a string is not closed on its line: a double quote is missing";
  if (std::isalpha(static_cast<unsigned char>(c)) || c == '_' || c == '\'') {
    while (at > 0 && std::isalnum(static_cast<unsigned char>(text[at - 1]))) --at;  // the word's start
    if (what.find("object key") != std::string::npos) return "keys are written in double quotes, as \"name\"";
    if (what.find("invalid literal") != std::string::npos)
      return "text is written in double quotes, as \"cap\" (only true, false and null go without)";
  }
  return "";
}

}  // namespace

nlohmann::json parseJsonText(const std::string& text, const std::string& file) {
  auto place = [&](std::size_t offset) {
    auto [line, col] = lineColumn(text, offset);
    return "line " + std::to_string(line) + ", column " + std::to_string(col);
  };
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    // nlohmann reports the byte just past the offending token.
    std::string what = e.what();
    const auto colon = what.find(": ");
    if (what.find("parse error") != std::string::npos && colon != std::string::npos) what = what.substr(colon + 2);
    std::size_t at = e.byte > 0 ? e.byte - 1 : 0;
    const std::string cause = likelyCause(text, what, at);
    throw InputError(file, place(at), "malformed JSON: " + (cause.empty() ? what : cause + " (" + what + ")"));
  } catch (const nlohmann::json::out_of_range& e) {
    // A number too large for a double, e.g. 1e999: not finite. Find it.
    std::string what = e.what();
    const auto q1 = what.find('\'');
    const auto q2 = q1 == std::string::npos ? q1 : what.find('\'', q1 + 1);
    std::string where;
    if (q2 != std::string::npos) {
      const auto at = text.find(what.substr(q1 + 1, q2 - q1 - 1));
      if (at != std::string::npos) where = place(at);
    }
    throw InputError(file, where, "a number is too large: not finite" +
                                      (q2 != std::string::npos ? " (" + what.substr(q1 + 1, q2 - q1 - 1) + ")" : ""));
  } catch (const nlohmann::json::exception& e) {
    throw InputError(file, "", std::string("malformed JSON: ") + e.what());
  }
}

nlohmann::json parseJsonFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", "cannot open the file for reading");
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw InputError(path, "", "cannot read the file");
  return parseJsonText(ss.str(), path);
}

void JsonReader::fail(const std::string& reason) const {
  throw InputError(file_, path_.empty() ? "(top level)" : path_, reason);
}

std::string JsonReader::childPath(std::string_view key) const {
  return path_.empty() ? std::string(key) : path_ + "." + std::string(key);
}

bool JsonReader::has(std::string_view key) const {
  return v_->is_object() && v_->contains(key);
}

JsonReader JsonReader::field(std::string_view key) const {
  requireObject();
  auto it = v_->find(key);
  if (it == v_->end()) fail("missing required field \"" + std::string(key) + "\"");
  return JsonReader(*it, file_, childPath(key));
}

std::optional<JsonReader> JsonReader::optionalField(std::string_view key) const {
  requireObject();
  auto it = v_->find(key);
  if (it == v_->end()) return std::nullopt;
  return JsonReader(*it, file_, childPath(key));
}

JsonReader JsonReader::at(std::size_t index) const {
  return JsonReader((*v_)[index], file_, path_ + "[" + std::to_string(index) + "]");
}

void JsonReader::onlyKeys(std::initializer_list<std::string_view> allowed) const {
  requireObject();
  for (auto it = v_->begin(); it != v_->end(); ++it) {
    bool ok = false;
    for (auto a : allowed) ok = ok || it.key() == a;
    if (!ok) {
      std::string list;
      for (auto a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
      throw InputError(file_, childPath(it.key()),
                       "unknown field \"" + it.key() + "\" (expected one of: " + list + ")");
    }
  }
}

void JsonReader::requireObject() const {
  if (!v_->is_object()) fail("expected an object, found " + kindName(*v_));
}

std::size_t JsonReader::arraySize() const {
  if (!v_->is_array()) fail("expected an array, found " + kindName(*v_));
  return v_->size();
}

std::string JsonReader::string() const {
  if (!v_->is_string()) fail("expected a string, found " + kindName(*v_));
  return v_->get<std::string>();
}

double JsonReader::number() const {
  if (!v_->is_number()) fail("expected a number, found " + kindName(*v_));
  const double d = v_->get<double>();
  if (!std::isfinite(d)) fail("the number is not finite");
  return d;
}

long long JsonReader::integer(long long lo, long long hi) const {
  if (!v_->is_number_integer() && !v_->is_number_unsigned()) {
    if (v_->is_number_float()) fail("expected an integer, found " + v_->dump());
    fail("expected an integer, found " + kindName(*v_));
  }
  if (v_->is_number_unsigned() && v_->get<unsigned long long>() > static_cast<unsigned long long>(hi))
    fail("the value " + v_->dump() + " is out of range [" + std::to_string(lo) + ", " +
         std::to_string(hi) + "]");
  const long long x = v_->get<long long>();
  if (x < lo || x > hi)
    fail("the value " + std::to_string(x) + " is out of range [" + std::to_string(lo) + ", " +
         std::to_string(hi) + "]");
  return x;
}

bool JsonReader::boolean() const {
  if (!v_->is_boolean()) fail("expected true or false, found " + kindName(*v_));
  return v_->get<bool>();
}

std::array<double, 3> JsonReader::vec3() const {
  if (!v_->is_array() || v_->size() != 3) fail("expected an array of 3 numbers");
  return {at(0).number(), at(1).number(), at(2).number()};
}

}  // namespace asmplan
