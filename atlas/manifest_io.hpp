#pragma once
/// \file manifest_io.hpp
/// Reading, validating and writing atlas.json (format "noodlepan-atlas", version 1; the JSON
/// layout is documented in docs/atlas-format.md). No image decoding here: np_atlas stays free of
/// OpenCV. To get the page pixels, see atlas/manifest_images.hpp (target np_atlas_images).
///
/// Typical use (the player):
///
///     const np::atlas::Manifest m = np::atlas::load_manifest(dir);   // throws np::UserError
///     for (const np::atlas::Page& p : m.pages) upload(dir / p.color, ...);
///     const np::atlas::FrameRect r = np::atlas::frame_rect(m, frame);  // where frame lives
///
/// Every problem is a `Diagnostic` naming atlas.json and the JSON key path ("pages[2].cols").

#include <filesystem>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "atlas/diagnostics.hpp"
#include "atlas/manifest.hpp"

namespace np::atlas {

/// Where one frame lies: page index and the frame's pixel rectangle inside that page.
struct FrameRect {
  int page = 0;       ///< index into Manifest::pages
  int x_px = 0;       ///< left edge in the page, px
  int y_px = 0;       ///< top edge in the page, px
  int width_px = 0;   ///< = Manifest::frame_width_px
  int height_px = 0;  ///< = Manifest::frame_height_px
};

/// Pixel size of a page image: cols * frame_width_px by rows * frame_height_px.
struct PageSize {
  int width_px = 0;
  int height_px = 0;
};

/// The manifest as JSON (keys in the documented order of docs/atlas-format.md).
nlohmann::json to_json(const Manifest& m);

/// Reads a manifest from parsed JSON. Missing keys, wrong types and out-of-range numbers are
/// reported into `diag` (file = `file`, key = JSON path); the returned value is only meaningful
/// when nothing was reported. Unknown keys are ignored (other tools may annotate the file).
/// Also runs `validate`.
Manifest from_json(const nlohmann::json& j, const std::string& file, Diagnostics& diag);

/// Checks a manifest without touching the file system: format and version, frame size and page
/// size limits (kMaxPagePx), frame and page counts (kMaxFrames, kMaxPages), pages tiling frames
/// 0..frame_count-1 contiguously with only the last page partly filled, one centroid per frame,
/// transitions inside the clip, page file names that stay inside the atlas directory.
void validate(const Manifest& m, const std::string& file, Diagnostics& diag);

/// Checks that every page file named by `m` exists as a regular file in `dir`.
void validate_files(const Manifest& m, const std::filesystem::path& dir, const std::string& file,
                    Diagnostics& diag);

/// True when `name` is a plain file name that stays in the atlas directory: not empty, no '/'
/// or '\\', not "." or "..", no control characters.
bool is_safe_file_name(const std::string& name);

/// The atlas directory for `path`: `path` itself, or its parent if `path` names atlas.json.
std::filesystem::path atlas_dir_of(const std::filesystem::path& path);

/// Reads `dir`/atlas.json (or the file itself if `dir` names it), parses, validates and checks
/// the page files. Returns nullopt with at least one diagnostic on any problem.
std::optional<Manifest> read_manifest(const std::filesystem::path& dir, Diagnostics& diag);

/// Like `read_manifest` but throws `np::UserError` (exit 2, bad input) whose one line is the
/// first problem (and says how many more there were).
Manifest load_manifest(const std::filesystem::path& dir);

/// Validates `m` and writes it to `dir`/atlas.json (pretty-printed, trailing newline). Throws
/// `np::UserError` with exit 3 when the file cannot be written, and with exit 1 (a bug in the
/// writer, not the user's fault) when `m` does not validate.
void write_manifest(const Manifest& m, const std::filesystem::path& dir);

/// Frames one page can hold: cols * rows.
inline int page_capacity(const Page& p) { return p.cols * p.rows; }

/// Pixel size of page `p` for frames of `m`'s size.
PageSize page_size(const Manifest& m, const Page& p);

/// Where frame `frame` (0 <= frame < m.frame_count) lies. Requires a valid manifest.
FrameRect frame_rect(const Manifest& m, int frame);

/// Converts a byte offset in `text` to a 1-based line and column (for JSON syntax errors).
void line_column_of(const std::string& text, std::size_t offset, int& line, int& column);

}  // namespace np::atlas
