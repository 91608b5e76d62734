#pragma once
/// \file sha256.hpp
/// SHA-256 of a file (OpenSSL's EVP digest), recorded in the manifest's source.sha256 so an atlas
/// names exactly the clip it was rendered from.

#include <filesystem>
#include <string>

namespace np::render {

/// Lower-case hex SHA-256 of the file at `path`. Throws np::UserError (exit 3) if it cannot be read.
std::string sha256_file(const std::filesystem::path& path);

/// Lower-case hex SHA-256 of `bytes`.
std::string sha256_hex(const std::string& bytes);

}  // namespace np::render
