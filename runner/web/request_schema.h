#pragma once
// Schema checks of a request body (JSON): an object holding only the keys a request
// knows, each of its type and within its range. Every failure is a WebError 400 (413 for
// a body over the limit) with one line naming the key.

#include <cstddef>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <string>

namespace facestudy::web {

inline constexpr size_t kMaxBodyBytes = 16 * 1024;

// The body parsed as a JSON object whose keys are all in `allowed`.
nlohmann::json ParseBody(const std::string& body, std::initializer_list<const char*> allowed);
bool HasField(const nlohmann::json& j, const char* key);
long long IntField(const nlohmann::json& j, const char* key, long long lo, long long hi);
double NumberField(const nlohmann::json& j, const char* key, double lo, double hi);
bool BoolField(const nlohmann::json& j, const char* key);
// A string of 1 to max_bytes bytes without control characters.
std::string TextField(const nlohmann::json& j, const char* key, size_t max_bytes);
// An object of at most max_keys entries, each a short string, number or boolean (a
// browser's environment): returned as compact JSON.
std::string FlatObjectField(const nlohmann::json& j, const char* key, size_t max_keys);
// The array under `key`: at most max_items entries, each an object whose keys are all in
// `allowed` (its fields are then read with the functions above).
const nlohmann::json& ObjectArrayField(const nlohmann::json& j, const char* key, size_t max_items,
                                       std::initializer_list<const char*> allowed);

}  // namespace facestudy::web
