#pragma once
// The server's cryptography, from OpenSSL's libcrypto: HMAC-SHA-256 for pseudonyms,
// session tokens and completion codes, the system's CSPRNG for the per-study secret, and a
// comparison whose time does not depend on where two strings differ.

#include <string>
#include <string_view>

namespace facestudy::web {

// HMAC-SHA-256 of `message` under `key`, as 64 lower-case hex digits (RFC 2104 / 4231).
std::string HmacSha256Hex(std::string_view key, std::string_view message);

// `bytes` random bytes from OpenSSL's RAND_bytes, as 2 x bytes hex digits.
std::string RandomHex(int bytes);

// a == b, in time that depends only on the lengths.
bool SameSecret(std::string_view a, std::string_view b);

}  // namespace facestudy::web
