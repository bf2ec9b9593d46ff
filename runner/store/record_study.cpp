#include "runner/store/record_study.h"

#include <filesystem>

#include "facestudy/common/input_error.h"
#include "facestudy/common/option_field.h"

namespace facestudy::store {

namespace fs = std::filesystem;

void CheckStudyProtocol(const StudyStore& s, const protocol::Protocol& p) {
  // One study, one protocol: another protocol's participants would mix two schedules.
  for (const auto& [key, value] :
       {std::pair<std::string, std::string>{"name", p.name}, {"seed", std::to_string(p.seed)}})
    if (const std::string old = s.StudyValue(key); !old.empty() && old != value)
      throw InputError(s.path(), 0,
                       "holds the study with " + key + " " + old + ", and " + p.file.string() +
                           " has " + key + " " + value +
                           ": use the study's own protocol, or a new " + OptionField("study") +
                           " folder");
}

void RecordStudy(StudyStore& s, const protocol::Protocol& p) {
  CheckStudyProtocol(s, p);
  s.SetStudyValue("name", p.name);
  s.SetStudyValue("stimuli", fs::absolute(p.stimuli).string());
  s.SetStudyValue("protocol", fs::absolute(p.file).string());
  s.SetStudyValue("seed", std::to_string(p.seed));  // the schedules'
}

}  // namespace facestudy::store
