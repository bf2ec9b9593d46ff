#pragma once
// The observer model a simulation runs with: the built-in one (ObserverModel's defaults)
// or one read from a file (`--observer FILE`, observer_file.h), with the values a user
// gave beside it taking the place of the model's. What `simulate` and `power` use.

#include <filesystem>
#include <map>
#include <optional>
#include <string>

#include "runner/simulate/observer.h"

namespace facestudy::simulate {

// Values given beside a model; each one set replaces the model's.
struct ObserverOverrides {
  std::optional<double> intercept;    // log-odds of preferring A at average metrics
  std::optional<double> speed_slope;  // log-odds per SD of head speed
  std::optional<double> lapse;        // lapse rate, 0 to 1
  // condition -> log-odds worth: each replaces that condition's worth in the model, or is
  // added to it; the model's other worths stay.
  std::map<std::string, double> worth;
  // question -> condition -> worth, merged the same way into the model's question_worth.
  std::map<std::string, std::map<std::string, double>> question_worth = {};
};

// `base` with each value of `overrides` that is set in its place.
ObserverModel ObserverWithOverrides(ObserverModel base, const ObserverOverrides& overrides);

// ObserverWithOverrides of the model in `file` (ReadObserverModel, which throws
// InputError for a bad file), or of the built-in ObserverModel{} when `file` is empty.
ObserverModel ObserverModelOf(const std::filesystem::path& file,
                              const ObserverOverrides& overrides);

}  // namespace facestudy::simulate
