#pragma once
/// \file json_reader.hpp
/// Typed access to one JSON object that reports every problem as a `Diagnostic` under its JSON
/// key path ("clips[2].motion.kind"). Shared by the atlas and set manifest readers so that both
/// word their errors alike.

#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "atlas/diagnostics.hpp"

namespace np::atlas {

/// Parses `text`, the content of `file`. A syntax error (with line:column) or a number no double
/// holds (`1e400`, naming the key it is the value of) adds one diagnostic with `fix` and returns
/// nullopt, so the JSON library's own messages never reach the user.
std::optional<nlohmann::json> parse_json(const std::string& text, const std::string& file, const std::string& fix,
                                         Diagnostics& diag);

class JsonReader {
 public:
  /// Reads members of `j`, which lives at `path` ("" = the root) of `file`. `missing_fix` is
  /// the fix printed when a required key is absent (e.g. "rebake the atlas with 'bake render'").
  JsonReader(const nlohmann::json& j, std::string path, const std::string& file, Diagnostics& diag,
             std::string missing_fix);

  /// The member `key`, or nullptr after reporting that it is missing.
  const nlohmann::json* get(const std::string& key);
  /// A string member ("" after reporting a problem).
  std::string string(const std::string& key);
  /// An integer member in [lo, hi] (0 after reporting a problem).
  long long integer(const std::string& key, long long lo, long long hi);
  /// A number member (0.0 after reporting a problem).
  double number(const std::string& key);
  /// The full key path of member `k`.
  std::string key(const std::string& k) const;
  /// Reports a problem with member `k` ("" = this object itself).
  void report(const std::string& k, const std::string& message, const std::string& fix);

 private:
  const nlohmann::json& j_;
  std::string path_;
  const std::string& file_;
  Diagnostics& diag_;
  std::string missing_fix_;
};

}  // namespace np::atlas
