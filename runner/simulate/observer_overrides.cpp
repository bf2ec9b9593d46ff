#include "runner/simulate/observer_overrides.h"

#include "runner/simulate/observer_file.h"

namespace facestudy::simulate {

ObserverModel ObserverWithOverrides(ObserverModel m, const ObserverOverrides& o) {
  m.intercept = o.intercept.value_or(m.intercept);
  m.speed_slope = o.speed_slope.value_or(m.speed_slope);
  m.lapse = o.lapse.value_or(m.lapse);
  for (const auto& [name, w] : o.worth) m.worth[name] = w;
  for (const auto& [question, worths] : o.question_worth)
    for (const auto& [name, w] : worths) m.question_worth[question][name] = w;
  return m;
}

ObserverModel ObserverModelOf(const std::filesystem::path& file, const ObserverOverrides& o) {
  return ObserverWithOverrides(file.empty() ? ObserverModel{} : ReadObserverModel(file), o);
}

}  // namespace facestudy::simulate
