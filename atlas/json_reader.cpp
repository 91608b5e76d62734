#include "atlas/json_reader.hpp"

#include <vector>

#include "atlas/bounded_file.hpp"
#include "atlas/manifest_io.hpp"

using nlohmann::json;

namespace np::atlas {

std::optional<json> parse_json(const std::string& text, const std::string& file, const std::string& fix,
                               Diagnostics& diag) {
  // The parser callback sees each key before its value, so the key an overflowing number belongs
  // to is known when the lexer throws on it; keys[d] is the last key read at depth d.
  std::vector<std::string> keys;
  const json::parser_callback_t track = [&keys](int depth, json::parse_event_t event, json& parsed) {
    if (event == json::parse_event_t::key) {
      keys.resize(static_cast<std::size_t>(depth));
      keys.push_back(parsed.get<std::string>());
    }
    return true;
  };
  try {
    return json::parse(text, track);
  } catch (const json::parse_error& e) {
    int line = 0;
    int column = 0;
    line_column_of(text, e.byte > 0 ? e.byte - 1 : 0, line, column);
    diag.add(Diagnostic{file, line, column, "", "not valid JSON", fix});
  } catch (const json::out_of_range&) {
    std::string key;
    for (const std::string& k : keys) key += (key.empty() ? "" : ".") + echo(k);
    diag.add(Diagnostic{file, 0, 0, key, "a number is outside the range of a double", fix});
  }
  return std::nullopt;
}

JsonReader::JsonReader(const json& j, std::string path, const std::string& file, Diagnostics& diag,
                       std::string missing_fix)
    : j_(j), path_(std::move(path)), file_(file), diag_(diag), missing_fix_(std::move(missing_fix)) {
  if (!j_.is_object()) report("", "expected a JSON object", "");
}

const json* JsonReader::get(const std::string& key) {
  if (!j_.is_object()) return nullptr;
  const auto it = j_.find(key);
  if (it == j_.end()) {
    report(key, "missing", missing_fix_);
    return nullptr;
  }
  return &*it;
}

std::string JsonReader::string(const std::string& key) {
  const json* v = get(key);
  if (v == nullptr) return {};
  if (!v->is_string()) {
    report(key, "expected a string", "");
    return {};
  }
  return v->get<std::string>();
}

long long JsonReader::integer(const std::string& key, long long lo, long long hi) {
  const json* v = get(key);
  if (v == nullptr) return 0;
  if (!v->is_number_integer()) {
    report(key, "expected an integer", "");
    return 0;
  }
  const long long x = v->get<long long>();
  if (x < lo || x > hi) {
    report(key, std::to_string(x) + " is outside [" + std::to_string(lo) + ", " + std::to_string(hi) + "]", "");
    return 0;
  }
  return x;
}

double JsonReader::number(const std::string& key) {
  const json* v = get(key);
  if (v == nullptr) return 0.0;
  if (!v->is_number()) {
    report(key, "expected a number", "");
    return 0.0;
  }
  return v->get<double>();
}

std::string JsonReader::key(const std::string& k) const { return path_.empty() ? k : path_ + "." + k; }

void JsonReader::report(const std::string& k, const std::string& message, const std::string& fix) {
  diag_.add(Diagnostic{file_, 0, 0, k.empty() ? path_ : key(k), message, fix});
}

}  // namespace np::atlas
