#include "atlas/bounded_file.hpp"

#include <fstream>
#include <istream>
#include <system_error>

namespace fs = std::filesystem;

namespace np {

std::string echo(std::string_view text) {
  if (text.size() <= kMaxEchoChars) return std::string(text);
  return std::string(text.substr(0, kMaxEchoChars - 3)) + "...";
}

std::optional<std::string> read_bounded(const fs::path& path, std::size_t max_bytes, const std::string& what,
                                        const std::string& fix, Diagnostics& diag) {
  const std::string file = path.string();
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (fs::exists(st) && !fs::is_regular_file(st)) {
    diag.add(Diagnostic{file, 0, 0, "", "is not a regular file", fix});
    return std::nullopt;
  }
  const auto too_large = [&] {
    diag.add(Diagnostic{file, 0, 0, "", "the file is larger than the " + std::to_string(max_bytes) +
                                            " bytes this reader accepts", fix});
    return std::nullopt;
  };
  if (fs::is_regular_file(st) && fs::file_size(path, ec) > max_bytes && !ec) return too_large();
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    diag.add(Diagnostic{file, 0, 0, "", "cannot read " + what + " (missing or unreadable)", fix});
    return std::nullopt;
  }
  // Read in chunks up to one byte past the limit: that tells a file that is too long whatever its
  // size claims (/proc files say 0), and a small file costs no limit-sized buffer.
  std::string text;
  char chunk[1 << 16];
  while (text.size() <= max_bytes) {
    in.read(chunk, sizeof chunk);
    if (in.gcount() <= 0) break;
    text.append(chunk, static_cast<std::size_t>(in.gcount()));
  }
  if (text.size() > max_bytes) return too_large();
  return text;
}

}  // namespace np
