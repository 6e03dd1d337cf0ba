// SHA-256 of a file (OpenSSL EVP), lowercase hex: the hash recorded in manifest.json for the
// dataset and every plugin.
#pragma once

#include <filesystem>
#include <string>

namespace slamperf::run {

std::string sha256_file(const std::filesystem::path& path);  // throws UserError
std::string sha256_hex(const void* data, size_t size);

}  // namespace slamperf::run
