#include "facestudy/formats/json_fields.h"

#include <cmath>
#include <fstream>

#include "facestudy/common/input_error.h"
#include "facestudy/common/regular_file.h"

namespace facestudy::formats {

namespace {
const char* TypeName(const nlohmann::json& v) {
  switch (v.type()) {
    case nlohmann::json::value_t::null:
      return "null";
    case nlohmann::json::value_t::object:
      return "an object";
    case nlohmann::json::value_t::array:
      return "an array";
    case nlohmann::json::value_t::string:
      return "a string";
    case nlohmann::json::value_t::boolean:
      return "a boolean";
    default:
      return "a number";
  }
}
}  // namespace

nlohmann::json JsonField::Parse(const std::filesystem::path& file) {
  RequireRegularFile(file);
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string(), 0, "cannot be opened");
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(file.string(), 0, std::string("is not valid JSON: ") + e.what());
  }
}

void JsonField::Fail(const std::string& problem) const {
  throw InputError(file_, 0, problem, path_.empty() ? "top level" : path_);
}

bool JsonField::Has(const std::string& key) const {
  return value_->is_object() && value_->contains(key);
}

JsonField JsonField::At(const std::string& key) const {
  if (!value_->is_object()) Fail(std::string("is ") + TypeName(*value_) + ", not an object");
  const auto it = value_->find(key);
  const std::string path = path_.empty() ? key : path_ + "." + key;
  if (it == value_->end()) JsonField(*value_, file_, path).Fail("is missing");
  return JsonField(*it, file_, path);
}

JsonField JsonField::At(size_t i) const {
  if (!value_->is_array() || i >= value_->size()) Fail("has no element " + std::to_string(i));
  return JsonField((*value_)[i], file_, path_ + "[" + std::to_string(i) + "]");
}

std::vector<JsonField> JsonField::Items() const {
  if (!value_->is_array()) Fail(std::string("is ") + TypeName(*value_) + ", not an array");
  std::vector<JsonField> out;
  for (size_t i = 0; i < value_->size(); ++i) out.push_back(At(i));
  return out;
}

std::vector<std::pair<std::string, JsonField>> JsonField::Members() const {
  if (!value_->is_object()) Fail(std::string("is ") + TypeName(*value_) + ", not an object");
  std::vector<std::pair<std::string, JsonField>> out;
  for (auto it = value_->begin(); it != value_->end(); ++it)
    out.emplace_back(it.key(), JsonField(it.value(), file_, path_ + "." + it.key()));
  return out;
}

std::string JsonField::String() const {
  if (!value_->is_string()) Fail(std::string("is ") + TypeName(*value_) + ", not a string");
  return value_->get<std::string>();
}

double JsonField::Number() const {
  if (value_->is_null()) return std::nan("");
  if (!value_->is_number()) Fail(std::string("is ") + TypeName(*value_) + ", not a number");
  return value_->get<double>();
}

long long JsonField::Integer() const {
  if (!value_->is_number_integer())
    Fail(std::string("is ") + TypeName(*value_) + ", not an integer");
  return value_->get<long long>();
}

bool JsonField::Bool() const {
  if (!value_->is_boolean()) Fail(std::string("is ") + TypeName(*value_) + ", not a boolean");
  return value_->get<bool>();
}

std::vector<std::string> JsonField::Strings() const {
  std::vector<std::string> out;
  for (const JsonField& f : Items()) out.push_back(f.String());
  return out;
}

std::vector<double> JsonField::Numbers() const {
  std::vector<double> out;
  for (const JsonField& f : Items()) out.push_back(f.Number());
  return out;
}

std::string JsonField::String(const std::string& key, const std::string& fallback) const {
  return Has(key) ? At(key).String() : fallback;
}

double JsonField::Number(const std::string& key, double fallback) const {
  return Has(key) ? At(key).Number() : fallback;
}

}  // namespace facestudy::formats
