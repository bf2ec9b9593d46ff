#pragma once
// The container layer of a glTF 2.0 file (.glb or .gltf): the JSON, its buffers, and the
// typed data of accessors (strided, normalised or sparse), every offset checked against
// the buffer it points into. What the data mean is gltf_import's business.
//
// Buffers come from the GLB's BIN chunk, from base64 `data:` URIs, or from files beside
// a .gltf: a relative path that stays inside the .gltf's folder after resolution, never
// an absolute path, `..` out of it, a symlink out of it, or a network URI.

#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace facestudy::model {

// Limits of what is read, so that a hostile file sizes no work: the file and each buffer
// at most 1 GiB, an accessor at most 2^24 elements.
constexpr uint64_t kGltfMaxBytes = uint64_t{1} << 30;
constexpr uint64_t kGltfMaxElements = uint64_t{1} << 24;

class GltfDocument {
 public:
  // Reads `path` (.glb by its magic, otherwise JSON). Throws InputError(path, 0, problem,
  // place) for a broken container, a missing or out-of-folder buffer, a bad base64 URI.
  static GltfDocument Read(const std::filesystem::path& path);

  const nlohmann::json& doc() const { return json_; }
  const std::string& source() const { return source_; }

  // Elements of accessor `index` whose type has `components` numbers (SCALAR 1, VEC2 2,
  // VEC3 3), as count x components floats, row after row; integer components are
  // scaled to [0,1] or [-1,1] when normalised. Throws InputError naming `place`.
  std::vector<float> Floats(int index, int components, const std::string& place) const;
  // A SCALAR accessor of unsigned integers (indices).
  std::vector<uint32_t> Indices(int index, const std::string& place) const;
  // The element count of accessor `index`.
  uint64_t Count(int index, const std::string& place) const;
  // The bytes of image `index` (from a bufferView, a data URI or a file beside the .gltf).
  std::string ImageBytes(int index) const;

  // Throws InputError(source, 0, problem, place).
  [[noreturn]] void Fail(const std::string& place, const std::string& problem) const;
  // json[key] of `object` as an int in [0, limit), or `fallback` when absent.
  int IndexAt(const nlohmann::json& object, const char* key, uint64_t limit, int fallback,
              const std::string& place) const;

 private:
  struct Raw {  // one accessor's bytes, before conversion
    const uint8_t* data = nullptr;
    uint64_t stride = 0, count = 0;
    int component_type = 0, components = 0;
    bool normalized = false;
  };
  Raw View(int view, uint64_t offset, uint64_t count, int type, int components,
           const std::string& place) const;
  std::vector<double> Numbers(int index, int components, const std::string& place) const;
  std::string ReadUri(const std::string& uri, const std::string& place) const;

  std::string source_;
  std::filesystem::path folder_;
  nlohmann::json json_;
  std::vector<std::string> buffers_;
};

}  // namespace facestudy::model
