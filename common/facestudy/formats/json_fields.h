#pragma once
// Typed reading of JSON files for the formats layer: every value is fetched by key with
// its type checked, and a wrong or missing one is an InputError naming the file and the
// key path (`expressions[3].head_speed_mm_s: is a string, not a number`).
// Internal to facestudy_formats; the stages use the typed Read/Write functions.

#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace facestudy::formats {

// A JSON value with the file it came from and its key path, for messages.
class JsonField {
 public:
  JsonField(const nlohmann::json& value, std::string file, std::string path)
      : value_(&value), file_(std::move(file)), path_(std::move(path)) {}

  // Throws InputError(file, 0, "is not valid JSON: ...") or "cannot be opened".
  static nlohmann::json Parse(const std::filesystem::path& file);

  bool Has(const std::string& key) const;
  // The member `key` of this object; throws when this is no object or `key` is absent.
  JsonField At(const std::string& key) const;
  // Element i of this array.
  JsonField At(size_t i) const;
  // The elements of this array (throws when this is no array).
  std::vector<JsonField> Items() const;
  // The members of this object, in key order.
  std::vector<std::pair<std::string, JsonField>> Members() const;

  std::string String() const;
  double Number() const;  // finite, or null read as NaN
  long long Integer() const;
  bool Bool() const;
  std::vector<std::string> Strings() const;
  std::vector<double> Numbers() const;

  // Optional members: the default when absent, a typed check when present.
  std::string String(const std::string& key, const std::string& fallback) const;
  double Number(const std::string& key, double fallback) const;

  [[noreturn]] void Fail(const std::string& problem) const;
  const nlohmann::json& raw() const { return *value_; }
  const std::string& file() const { return file_; }

 private:
  const nlohmann::json* value_;
  std::string file_, path_;
};

}  // namespace facestudy::formats
