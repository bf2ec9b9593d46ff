#include "runner/web/request_schema.h"

#include <cmath>

#include "runner/web/web_study.h"

namespace facestudy::web {

using nlohmann::json;

namespace {

const json& Required(const json& j, const char* key) {
  auto it = j.find(key);
  if (it == j.end()) throw WebError(400, std::string("missing field '") + key + "'");
  return *it;
}

bool Printable(const std::string& s) {
  for (const unsigned char c : s)
    if (c < 0x20 || c == 0x7f) return false;
  return true;
}

// WebError 400 naming the first key of object `j` that is not in `allowed`; `where`
// prefixes the line ("" for the body itself).
void CheckKeys(const json& j, std::initializer_list<const char*> allowed,
               const std::string& where) {
  for (const auto& [key, value] : j.items()) {
    bool known = false;
    for (const char* a : allowed) known |= key == a;
    if (!known) {
      const std::string shown = Printable(key) && key.size() <= 40 ? key : "(unprintable)";
      throw WebError(400, where + "unknown field '" + shown + "'");
    }
  }
}

}  // namespace

json ParseBody(const std::string& body, std::initializer_list<const char*> allowed) {
  if (body.size() > kMaxBodyBytes)
    throw WebError(413, "request body over " + std::to_string(kMaxBodyBytes) + " bytes");
  json j = json::parse(body, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded()) throw WebError(400, "request body is not JSON");
  if (!j.is_object()) throw WebError(400, "request body is not a JSON object");
  CheckKeys(j, allowed, "");
  return j;
}

bool HasField(const json& j, const char* key) {
  return j.contains(key) && !j.at(key).is_null();
}

long long IntField(const json& j, const char* key, long long lo, long long hi) {
  const json& v = Required(j, key);
  if (!v.is_number_integer() && !v.is_number_unsigned())
    throw WebError(400, std::string("field '") + key + "' must be an integer");
  if (v.is_number_unsigned() && v.get<unsigned long long>() > static_cast<unsigned long long>(hi))
    throw WebError(400, std::string("field '") + key + "' is out of range");
  const long long x = v.get<long long>();
  if (x < lo || x > hi)
    throw WebError(400, std::string("field '") + key + "' must be " + std::to_string(lo) + " to " +
                            std::to_string(hi));
  return x;
}

double NumberField(const json& j, const char* key, double lo, double hi) {
  const json& v = Required(j, key);
  if (!v.is_number()) throw WebError(400, std::string("field '") + key + "' must be a number");
  const double x = v.get<double>();
  if (!std::isfinite(x) || x < lo || x > hi)
    throw WebError(400, std::string("field '") + key + "' is out of range");
  return x;
}

bool BoolField(const json& j, const char* key) {
  const json& v = Required(j, key);
  if (!v.is_boolean())
    throw WebError(400, std::string("field '") + key + "' must be true or false");
  return v.get<bool>();
}

std::string TextField(const json& j, const char* key, size_t max_bytes) {
  const json& v = Required(j, key);
  if (!v.is_string()) throw WebError(400, std::string("field '") + key + "' must be a string");
  const std::string s = v.get<std::string>();
  if (s.empty() || s.size() > max_bytes || !Printable(s))
    throw WebError(400, std::string("field '") + key + "' must be 1 to " +
                            std::to_string(max_bytes) + " printable characters");
  return s;
}

std::string FlatObjectField(const json& j, const char* key, size_t max_keys) {
  const json& v = Required(j, key);
  if (!v.is_object() || v.size() > max_keys)
    throw WebError(400, std::string("field '") + key + "' must be an object of at most " +
                            std::to_string(max_keys) + " entries");
  for (const auto& [k, x] : v.items()) {
    const bool ok_key = !k.empty() && k.size() <= 40 && Printable(k);
    const bool ok_value = x.is_boolean() || (x.is_number() && std::isfinite(x.get<double>())) ||
                          (x.is_string() && x.get<std::string>().size() <= 512);
    if (!ok_key || !ok_value)
      throw WebError(400, std::string("field '") + key +
                              "' holds an entry that is not a short string, number or boolean");
  }
  return v.dump(-1, ' ', false, json::error_handler_t::replace);
}

const json& ObjectArrayField(const json& j, const char* key, size_t max_items,
                             std::initializer_list<const char*> allowed) {
  const json& v = Required(j, key);
  if (!v.is_array() || v.size() > max_items)
    throw WebError(400, std::string("field '") + key + "' must be an array of at most " +
                            std::to_string(max_items) + " objects");
  for (size_t i = 0; i < v.size(); ++i) {
    const std::string where = std::string("field '") + key + "', entry " + std::to_string(i + 1);
    if (!v[i].is_object()) throw WebError(400, where + ": not an object");
    CheckKeys(v[i], allowed, where + ": ");
  }
  return v;
}

}  // namespace facestudy::web
