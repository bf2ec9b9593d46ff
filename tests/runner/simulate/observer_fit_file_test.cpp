// `facestudy observer fit`'s summary (runner/simulate/observer_fit_file.h): the loss
// before and after, every fitted parameter at the start and fitted, the check, the file.
#include "runner/simulate/observer_fit_file.h"

#include <gtest/gtest.h>

#include "facestudy/common/number_text.h"

namespace facestudy::simulate {
namespace {

TEST(ObserverFitFileTest, TheReportIsTheFitAsPrinted) {
  ObserverFitSummary s;
  s.fit.model.intercept = 0.5, s.fit.model.bias_sd = 0.75;
  s.fit.loss_start = 2.5, s.fit.loss = 0.125, s.fit.evaluations = 40;
  s.studies = 20, s.participants = 8, s.seconds = 1.5, s.out = "fitted.toml";
  const std::string r = s.BriefReport();
  const std::string head =
      "fitted by simulated moments: loss 2.5000 -> 0.1250 in 40 evaluations of 20 studies "
      "(1.5 s)\n\nparameter             start     fitted\n"
      "intercept            " +
      NumberText("%6.4f", ObserverModel{}.intercept) + "     0.5000\n";
  EXPECT_EQ(r.substr(0, head.size()), head) << r;
  for (const std::string& name : FittedObserverParameters())
    EXPECT_NE(r.find("\n" + name + std::string(16 - name.size(), ' ') + " "), std::string::npos)
        << name;
  EXPECT_NE(r.find("\nbias_sd          " + NumberText("%10.4f", ObserverModel{}.bias_sd) +
                   "     0.7500\n"),
            std::string::npos)
      << r;
  EXPECT_NE(r.find("0 of 0 of the paper's values lie inside"), std::string::npos);
  EXPECT_EQ(r.substr(r.size() - 19), "\nwrote fitted.toml\n");
}

}  // namespace
}  // namespace facestudy::simulate
