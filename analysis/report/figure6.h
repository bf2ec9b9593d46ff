#pragma once
// The paper's Figure 6, drawn with cairo: bars of mean preference for technique A per
// expression with SEM whiskers, significant ones (p < .05 one-tailed) in a light colour,
// chance (0.5) dashed, and the average head speed (mm/s) as a line on the right axis.

#include <string>

#include "analysis/study/study_analysis.h"

namespace facestudy::report {

// The figure, 900 x 520 (px for PNG, pt for SVG), as the bytes of an SVG or a PNG file.
std::string Figure6(const study::StudyResults& results, bool svg);

}  // namespace facestudy::report
