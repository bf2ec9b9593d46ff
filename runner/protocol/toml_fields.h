#pragma once
// The protocol reader's TOML fields, shared by its files (protocol.cpp, design.cpp) and
// the observer file (simulate/observer_file.cpp): a file parsed, a node's line, the keys a
// table may have, a table, and a typed value with its fallback.
// Every problem is an InputError(file, line, problem).

#include <toml++/toml.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <set>
#include <string>
#include <type_traits>

#include "facestudy/common/input_error.h"

namespace facestudy::protocol::fields {

inline int Line(const toml::node& n) {
  return static_cast<int>(n.source().begin.line);
}

// The TOML file `file`, parsed; a syntax error is InputError(file, its line, ...).
inline toml::table ParseFile(const std::string& file) {
  try {
    return toml::parse_file(file);
  } catch (const toml::parse_error& e) {
    throw InputError(file, static_cast<int>(e.source().begin.line), std::string(e.description()));
  }
}

inline void OnlyKeys(const toml::table& t, const std::string& file, const std::string& where,
                     const std::set<std::string>& allowed) {
  for (auto&& [k, v] : t)
    if (!allowed.count(std::string(k.str())))
      throw InputError(file, Line(v), "unknown key '" + std::string(k.str()) + "' in " + where);
}

inline const toml::table& Table(const toml::table& root, const std::string& file, const char* name,
                                bool required) {
  static const toml::table empty;
  const toml::node* n = root.get(name);
  if (!n) {
    if (required) throw InputError(file, 1, std::string("missing [") + name + "] table");
    return empty;
  }
  if (!n->is_table()) throw InputError(file, Line(*n), std::string(name) + " must be a table");
  return *n->as_table();
}

template <typename T>
T Get(const toml::table& t, const std::string& file, const char* key, T fallback,
      bool required = false) {
  const toml::node* n = t.get(key);
  if (!n) {
    if (required) throw InputError(file, Line(t), std::string("missing key '") + key + "'");
    return fallback;
  }
  if constexpr (std::is_same_v<T, double>) {
    if (auto v = n->value<double>()) return *v;
  } else if constexpr (std::is_same_v<T, bool>) {
    if (n->is_boolean()) return *n->value<bool>();
  } else if constexpr (std::is_integral_v<T>) {
    if (n->is_integer()) {
      const int64_t v = *n->value<int64_t>();
      if (v < std::numeric_limits<T>::min() || v > std::numeric_limits<T>::max())
        throw InputError(file, Line(*n),
                         std::string("'") + key + "' = " + std::to_string(v) + " is out of range");
      return static_cast<T>(v);
    }
  } else {
    if (n->is_string()) return *n->value<std::string>();
  }
  throw InputError(file, Line(*n), std::string("'") + key + "' has the wrong type");
}

// Node `n` (of key `key`) as a finite number; InputError(file, its line) otherwise.
inline double FiniteNumber(const toml::node& n, const std::string& file, const std::string& key) {
  const std::optional<double> v = n.value<double>();
  if (!v || !std::isfinite(*v))
    throw InputError(file, Line(n), "'" + key + "' must be a finite number");
  return *v;
}

}  // namespace facestudy::protocol::fields
