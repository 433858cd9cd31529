// The parameter reader (params.hpp).
#include "blocks/benches/params.hpp"

#include <algorithm>
#include <fmt/format.h>
#include <optional>

namespace hwsim::schematics {

microcode::Program builtin_program(const std::string& id) {
  return microcode::assemble(microcode::builtin(id), "builtin:microcode/" + id + ".uc");
}

ParamReader::ParamReader(const Params& p, std::string id) : given_(p), values_(p.values), id_(std::move(id)) {}

ParamReader::ParamReader(std::map<std::string, std::string> values, std::string id, std::string prefix)
    : values_(std::move(values)), id_(std::move(id)), prefix_(std::move(prefix)) {}

const std::string* ParamReader::given(const std::string& name) {
  if (std::find(known_.begin(), known_.end(), name) == known_.end()) known_.push_back(name);
  auto it = values_.find(name);
  return it == values_.end() ? nullptr : &it->second;
}

namespace {
// All of `v` read by `parse` (std::stoi or std::stod) if it lies in [lo, hi]
// (NaN does not), else nothing.
template <class T, class Parse> std::optional<T> number_in(const std::string& v, Parse parse, T lo, T hi) {
  try {
    std::size_t used = 0;
    const T x = parse(v, &used);
    if (used == v.size() && x >= lo && x <= hi) return x;
  } catch (...) {}
  return std::nullopt;
}
} // namespace

template <class T, class Parse>
T ParamReader::number(const std::string& name, T dflt, T lo, T hi, Parse parse, const char* kind) {
  const std::string* v = given(name);
  if (!v) return keep(name, dflt);
  const auto x = number_in(*v, parse, lo, hi);
  if (!x) throw InputError(fmt::format("{}{} must be {} from {} to {}, not '{}'", prefix_, name, kind, lo, hi, *v));
  return keep(name, *x);
}

int ParamReader::whole(const std::string& name, int dflt, int lo, int hi) {
  return number(
      name, dflt, lo, hi, [](const std::string& t, std::size_t* used) { return std::stoi(t, used); }, "a whole number");
}

double ParamReader::real(const std::string& name, double dflt, double lo, double hi) {
  return number(
      name, dflt, lo, hi, [](const std::string& t, std::size_t* used) { return std::stod(t, used); }, "a number");
}

std::string ParamReader::choice(const std::string& name, const std::vector<std::string>& choices) {
  return choice(name, choices, choices.front());
}

std::string ParamReader::choice(const std::string& name, const std::vector<std::string>& choices,
                                const std::string& dflt) {
  const std::string* v = given(name);
  if (!v) return keep(name, dflt);
  for (const auto& c : choices)
    if (c == *v) return keep(name, c);
  std::string list;
  for (const auto& c : choices) list += (list.empty() ? "" : ", ") + c;
  throw InputError(fmt::format("{}{} must be one of {}, not '{}'", prefix_, name, list, *v));
}

std::string ParamReader::text(const std::string& name, const std::string& dflt) {
  const std::string* v = given(name);
  return keep(name, v ? *v : dflt);
}

int ParamReader::keep(const std::string& name, int v) {
  in_force_[name] = std::to_string(v);
  return v;
}

double ParamReader::keep(const std::string& name, double v) {
  in_force_[name] = fmt::format("{}", v);
  return v;
}

std::string ParamReader::keep(const std::string& name, const std::string& v) {
  in_force_[name] = v;
  return v;
}

ParamReader ParamReader::block(const std::string& prefix, std::map<std::string, std::string> base) {
  known_.push_back(prefix + "NAME");
  for (auto it = values_.begin(); it != values_.end();)
    if (it->first.rfind(prefix, 0) == 0) {
      base[it->first.substr(prefix.size())] = it->second;
      it = values_.erase(it);
    } else {
      ++it;
    }
  return ParamReader(std::move(base), id_, prefix_ + prefix);
}

microcode::Program ParamReader::program(const std::string& id) {
  microcode::Program builtin = builtin_program(id);
  if (given_.microcode_text.empty()) return builtin;
  return microcode::assemble(given_.microcode_text, given_.microcode_file, std::move(builtin.fields),
                             std::move(builtin.status));
}

void ParamReader::finish() const {
  for (const auto& [k, v] : values_) {
    if (std::find(known_.begin(), known_.end(), k) != known_.end()) continue;
    std::string list;
    for (const auto& n : known_) list += (list.empty() ? "" : ", ") + prefix_ + n;
    throw InputError(
        fmt::format("{} has no parameter '{}{}' (parameters: {})", id_, prefix_, k, list.empty() ? "none" : list));
  }
}

} // namespace hwsim::schematics
