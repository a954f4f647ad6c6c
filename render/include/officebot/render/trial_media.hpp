#pragma once
/// \file The trial kinds' media (trials::Media) from this renderer: an OsmesaCamera per worker
/// and office, NoisyCamera for `camera_noise`, EpisodeVideo and EpisodeReplay for `video` and
/// `replay`. Part of officebot::render_trials (render/CMakeLists.txt).
#include <memory>

#include "officebot/trials/media.hpp"

namespace officebot::render {

/// The renderer's media for the trial kinds (stateless; one serves every worker thread).
[[nodiscard]] std::shared_ptr<const trials::Media> trial_media();

}  // namespace officebot::render
