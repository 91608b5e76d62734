#pragma once
/// \file bounded_file.hpp
/// Bounded reading of the files the programs take from outside (atlas.json, set.json, input
/// traces): a reader must cost bounded time and memory whatever it is pointed at (/dev/zero, a
/// FIFO, a directory, a multi-gigabyte file), and an error line must stay one short line.

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "atlas/diagnostics.hpp"

namespace np {

/// The most characters of an input token an error line quotes (a 16 MB number must not become a
/// 16 MB line).
inline constexpr std::size_t kMaxEchoChars = 40;

/// `text` as an error line may quote it: at most kMaxEchoChars characters, "..." marking a cut.
std::string echo(std::string_view text);

/// The whole of `path` when it is a regular file of at most `max_bytes` bytes. Otherwise adds one
/// diagnostic (cannot read `what`, e.g. "the manifest"; not a regular file; too large: each
/// naming the file and `fix`) and returns nullopt. Never reads more than max_bytes + 1 bytes.
std::optional<std::string> read_bounded(const std::filesystem::path& path, std::size_t max_bytes,
                                        const std::string& what, const std::string& fix, Diagnostics& diag);

}  // namespace np
