#include "atlas/json_reader.hpp"

using nlohmann::json;

namespace np::atlas {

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
