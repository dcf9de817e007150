// Typed, path-aware access to a parsed JSON document, so that every loader
// error names the file and the JSON path of the offending value.
#pragma once

#include <array>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "core/support/InputError.hpp"

namespace asmplan {

// Parses text as JSON; a syntax error becomes an InputError with line and column.
nlohmann::json parseJsonText(const std::string& text, const std::string& file);
// Reads a file and parses it; unreadable files are InputErrors too.
nlohmann::json parseJsonFile(const std::string& path);

class JsonReader {
 public:
  JsonReader(const nlohmann::json& value, std::string file, std::string path = "")
      : v_(&value), file_(std::move(file)), path_(std::move(path)) {}

  const nlohmann::json& value() const { return *v_; }
  const std::string& path() const { return path_; }
  const std::string& file() const { return file_; }

  [[noreturn]] void fail(const std::string& reason) const;

  bool has(std::string_view key) const;
  JsonReader field(std::string_view key) const;  // required
  std::optional<JsonReader> optionalField(std::string_view key) const;
  JsonReader at(std::size_t index) const;
  // Rejects keys outside `allowed`, naming the first unknown one.
  void onlyKeys(std::initializer_list<std::string_view> allowed) const;

  void requireObject() const;
  std::size_t arraySize() const;  // requires an array
  std::string string() const;
  double number() const;  // finite
  long long integer(long long lo, long long hi) const;
  bool boolean() const;
  std::array<double, 3> vec3() const;

 private:
  std::string childPath(std::string_view key) const;
  const nlohmann::json* v_;
  std::string file_;
  std::string path_;
};

}  // namespace asmplan
