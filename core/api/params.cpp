#include "core/api/params.hpp"

#include <cmath>
#include <sstream>

namespace strand {

namespace {

std::string format_number(double v) {
  std::ostringstream s;
  s.precision(12);
  s << v;
  return s.str();
}

std::string join(const std::vector<std::string>& items, const std::string& sep) {
  std::string out;
  for (std::size_t i = 0; i < items.size(); ++i) out += (i ? sep : "") + items[i];
  return out;
}

}  // namespace

std::string to_string(ParamType type) {
  switch (type) {
    case ParamType::real: return "number";
    case ParamType::integer: return "integer";
    case ParamType::boolean: return "boolean";
    case ParamType::text: return "string";
    case ParamType::choice: return "choice";
    case ParamType::real_list: return "list of numbers";
    case ParamType::text_list: return "list of strings";
    case ParamType::object: return "object";
  }
  return "?";
}

std::string ParamSpec::expectation() const {
  std::string s;
  if (type == ParamType::choice) return "one of: " + join(choices, ", ");
  if (type == ParamType::object) return "a map with a 'type' key naming a " + object_kind;
  s = (list_size > 0 ? "list of " + std::to_string(list_size) + " numbers" : to_string(type));
  if (type == ParamType::real || type == ParamType::integer || type == ParamType::real_list) {
    std::vector<std::string> bounds;
    if (std::isfinite(min)) bounds.push_back((min_exclusive ? "> " : ">= ") + format_number(min));
    if (std::isfinite(max)) bounds.push_back((max_exclusive ? "< " : "<= ") + format_number(max));
    if (!bounds.empty()) s += " " + join(bounds, " and ");
  }
  return s;
}

ParamBuilder& ParamBuilder::defaults_to(ParamValue value) {
  spec_.required = false;
  // Accept integer literals for real parameters: s.real("k", ..).defaults_to(1).
  if (spec_.type == ParamType::real && std::holds_alternative<long>(value))
    value = static_cast<double>(std::get<long>(value));
  spec_.default_value = std::move(value);
  return *this;
}
ParamBuilder& ParamBuilder::optional() {
  spec_.required = false;
  return *this;
}
ParamBuilder& ParamBuilder::positive() { return above(0.0); }
ParamBuilder& ParamBuilder::non_negative() { return at_least(0.0); }
ParamBuilder& ParamBuilder::at_least(double v) {
  spec_.min = v;
  spec_.min_exclusive = false;
  return *this;
}
ParamBuilder& ParamBuilder::above(double v) {
  spec_.min = v;
  spec_.min_exclusive = true;
  return *this;
}
ParamBuilder& ParamBuilder::at_most(double v) {
  spec_.max = v;
  spec_.max_exclusive = false;
  return *this;
}
ParamBuilder& ParamBuilder::below(double v) {
  spec_.max = v;
  spec_.max_exclusive = true;
  return *this;
}
ParamBuilder& ParamBuilder::size(int n) {
  spec_.list_size = n;
  return *this;
}

ParamBuilder ParamSchema::add(const std::string& name, const std::string& doc, ParamType type) {
  if (find(name)) throw Error("parameter '" + name + "' declared twice in one schema");
  ParamSpec spec;
  spec.name = name;
  spec.doc = doc;
  spec.type = type;
  specs_.push_back(std::move(spec));
  return ParamBuilder(specs_.back());
}

ParamBuilder ParamSchema::real(const std::string& n, const std::string& d) {
  return add(n, d, ParamType::real);
}
ParamBuilder ParamSchema::integer(const std::string& n, const std::string& d) {
  return add(n, d, ParamType::integer);
}
ParamBuilder ParamSchema::boolean(const std::string& n, const std::string& d) {
  return add(n, d, ParamType::boolean);
}
ParamBuilder ParamSchema::text(const std::string& n, const std::string& d) {
  return add(n, d, ParamType::text);
}
ParamBuilder ParamSchema::choice(const std::string& n, std::vector<std::string> choices,
                                 const std::string& d) {
  ParamBuilder b = add(n, d, ParamType::choice);
  specs_.back().choices = std::move(choices);
  return b;
}
ParamBuilder ParamSchema::real_list(const std::string& n, const std::string& d) {
  return add(n, d, ParamType::real_list);
}
ParamBuilder ParamSchema::text_list(const std::string& n, const std::string& d) {
  return add(n, d, ParamType::text_list);
}
ParamBuilder ParamSchema::object(const std::string& n, const std::string& kind,
                                 const std::string& d) {
  ParamBuilder b = add(n, d, ParamType::object);
  specs_.back().object_kind = kind;
  return b;
}

void ParamSchema::append(const ParamSchema& other) {
  for (const auto& spec : other.specs_) {
    if (find(spec.name)) throw Error("parameter '" + spec.name + "' declared twice in one schema");
    specs_.push_back(spec);
  }
}

const ParamSpec* ParamSchema::find(const std::string& name) const {
  for (const auto& s : specs_)
    if (s.name == name) return &s;
  return nullptr;
}

Error located_error(const SourceLocation& where, const std::string& path,
                    const std::string& message) {
  return Error(where.to_string() + " " + (path.empty() ? std::string() : path + ": ") + message);
}

const ParamValue& Params::get(const std::string& name) const {
  auto it = values_.find(name);
  if (it == values_.end())
    throw Error("internal: parameter '" + name + "' of " + path_ + " was not declared or set");
  return it->second.first;
}

template <class T>
static const T& typed(const ParamValue& v, const std::string& name) {
  if (const T* p = std::get_if<T>(&v)) return *p;
  throw Error("internal: parameter '" + name + "' read with the wrong type");
}

double Params::real(const std::string& name) const { return typed<double>(get(name), name); }
long Params::integer(const std::string& name) const { return typed<long>(get(name), name); }
bool Params::boolean(const std::string& name) const { return typed<bool>(get(name), name); }
const std::string& Params::text(const std::string& name) const {
  return typed<std::string>(get(name), name);
}
const std::vector<double>& Params::real_list(const std::string& name) const {
  return typed<std::vector<double>>(get(name), name);
}
const std::vector<std::string>& Params::text_list(const std::string& name) const {
  return typed<std::vector<std::string>>(get(name), name);
}
const ObjectSpec& Params::object(const std::string& name) const {
  return *typed<std::shared_ptr<const ObjectSpec>>(get(name), name);
}

SourceLocation Params::location(const std::string& name) const {
  auto it = values_.find(name);
  return it == values_.end() ? block_location_ : it->second.second;
}

Error Params::error(const std::string& name, const std::string& message) const {
  return located_error(location(name), path_.empty() ? name : path_ + "." + name, message);
}

Error Params::error(const std::string& message) const {
  return located_error(block_location_, path_, message);
}

void Params::set(const std::string& name, ParamValue value, SourceLocation where) {
  values_[name] = {std::move(value), std::move(where)};
}

}  // namespace strand
