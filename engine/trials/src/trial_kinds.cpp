// Registers the trial kinds `delivery` (delivery_kind.cpp) and `tasks` (tasks_kind.cpp).
#include "officebot/trials/kinds.hpp"

#include "kind_support.hpp"

namespace officebot::trials {

void register_trial_kinds(lab::Registry& registry, std::shared_ptr<OfficeCatalogue> offices, std::shared_ptr<const Media> media) {
  registry.add_kind(detail::make_delivery_kind(offices, media));
  registry.add_kind(detail::make_tasks_kind(std::move(offices), std::move(media)));
}

}  // namespace officebot::trials
