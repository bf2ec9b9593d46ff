#pragma once
// For readers that take a path: the fuzz input written to one file per process in
// /dev/shm (memory, not disk), rewritten for every input.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

inline std::filesystem::path FuzzFile(const uint8_t* data, size_t size, const std::string& name) {
  const std::filesystem::path dir =
      std::filesystem::path("/dev/shm") / ("facestudy_fuzz_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::filesystem::path path = dir / name;
  std::ofstream(path, std::ios::binary | std::ios::trunc)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path;
}
