#include <stdexcept>

#include "officebot/lab/kind.hpp"

namespace officebot::lab {

void Registry::add_kind(std::unique_ptr<TrialKind> kind) {
  const std::string name(kind->name());
  if (kinds_.count(name) != 0) throw std::invalid_argument("trial kind '" + name + "' is registered twice");
  kinds_.emplace(name, std::move(kind));
}

void Registry::add_figure(std::unique_ptr<FigureMaker> maker) {
  const std::string type(maker->type());
  if (figures_.count(type) != 0) throw std::invalid_argument("figure type '" + type + "' is registered twice");
  figures_.emplace(type, std::move(maker));
}

const TrialKind* Registry::kind(std::string_view name) const {
  const auto it = kinds_.find(name);
  return it == kinds_.end() ? nullptr : it->second.get();
}

const FigureMaker* Registry::figure(std::string_view type) const {
  const auto it = figures_.find(type);
  return it == figures_.end() ? nullptr : it->second.get();
}

std::vector<std::string> Registry::kind_names() const {
  std::vector<std::string> out;
  for (const auto& [name, kind] : kinds_) out.push_back(name);
  return out;
}

std::vector<std::string> Registry::figure_types() const {
  std::vector<std::string> out;
  for (const auto& [type, maker] : figures_) out.push_back(type);
  return out;
}

}  // namespace officebot::lab
