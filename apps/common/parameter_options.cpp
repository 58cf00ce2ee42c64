/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include "parameter_options.h"

#include <initializer_list>
#include <string>
#include <utility>

namespace pcl {
namespace sgc {
namespace apps {
namespace {

/** The value of flag, one of the names in choices (all listed in the error otherwise). */
template <typename T>
bool
readChoice(const CommandLine& line,
           const char* flag,
           std::initializer_list<std::pair<const char*, T>> choices,
           T& value,
           std::string& error)
{
  if (!line.has(flag))
    return true;
  const std::string& text = line.values(flag).front();
  std::string names;
  for (const auto& [name, choice] : choices) {
    if (text == name) {
      value = choice;
      return true;
    }
    names += names.empty() ? name : std::string(", ") + name;
  }
  error = "invalid value '" + text + "' for " + flag + " (use " + names + ")";
  return false;
}

} // namespace

bool
readParameters(const CommandLine& line, pcl::sgc::Parameters& p, std::string& error)
{
  return line.readNumber("-vertices", p.target_vertices, error) &&
         line.readNumber("-seed", p.seed, error) &&
         line.readNumber("-threads", p.num_threads, error) &&
         line.readNumber("-max_samples", p.max_samples, error) &&
         line.readNumber("-epsilon_winner", p.epsilon_winner, error) &&
         line.readNumber("-epsilon_neighbour", p.epsilon_neighbour, error) &&
         line.readNumber("-steps_per_split", p.steps_per_split, error) &&
         line.readNumber("-splits_per_collapse", p.splits_per_collapse, error) &&
         line.readNumber("-min_resource", p.min_resource, error) &&
         line.readNumber("-counter_memory", p.counter_memory, error) &&
         line.readNumber("-settle_steps", p.settle_steps_per_vertex, error) &&
         line.readNumber("-settle_smoothing", p.settle_smoothing, error) &&
         line.readNumber("-settle_decay", p.settle_decay, error) &&
         line.readNumber("-fit_iterations", p.fit_iterations, error) &&
         line.readNumber("-flip_interval", p.flip_interval, error) &&
         line.readNumber("-target_error", p.target_error, error) &&
         line.readNumber("-topology", p.topology_learning, error) &&
         line.readNumber("-granularity", p.granularity_adaption, error) &&
         line.readNumber("-equalize_density", p.equalize_density, error) &&
         line.readNumber("-sharp_features", p.sharp_features, error) &&
         line.readNumber("-feature_angle", p.feature_angle, error) &&
         line.readNumber("-granularity_strength", p.granularity_strength, error) &&
         line.readNumber("-epsilon_acute", p.epsilon_acute, error) &&
         line.readNumber("-degenerate_valence", p.degenerate_valence, error) &&
         line.readNumber("-degenerate_acute", p.degenerate_acute, error) &&
         line.readNumber("-degenerate_neighbours", p.degenerate_neighbours, error) &&
         line.readNumber("-nasty_acute", p.nasty_acute, error) &&
         line.readNumber("-nasty_valence", p.nasty_valence, error) &&
         line.readNumber("-depth_image", p.depth_image, error) &&
         line.readNumber("-depth_noise", p.depth_noise, error) &&
         readChoice<pcl::sgc::DepthNoiseModel>(line, "-depth_noise_model",
                                               {{"structured_light", pcl::sgc::DepthNoiseModel::structured_light},
                                                {"stereo", pcl::sgc::DepthNoiseModel::stereo},
                                                {"time_of_flight", pcl::sgc::DepthNoiseModel::time_of_flight}},
                                               p.depth_noise_model, error) &&
         readChoice<pcl::sgc::InitialSurface>(line, "-surface",
                                              {{"auto", pcl::sgc::InitialSurface::automatic},
                                               {"closed", pcl::sgc::InitialSurface::closed},
                                               {"sheet", pcl::sgc::InitialSurface::sheet}},
                                              p.initial_surface, error);
}

} // namespace apps
} // namespace sgc
} // namespace pcl
