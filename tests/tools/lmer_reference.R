# The reference values of tests/analysis/stats/lmm_test.cpp: lme4::lmer (Debian's
# r-cran-lme4) by REML for a linear model with crossed random intercepts, as
# analysis/stats/lmm.h fits it. Reads a case file from stdin:
#   first line "n p levels1 levels2", then n lines "y group1 group2 x_1 ... x_p"
# (groups 0-based, x_1 the intercept column), and prints one line
#   "reml sd1 sd2 sd_residual beta_1 se_1 ... beta_p se_p".
#   Rscript tests/tools/lmer_reference.R < case.txt
suppressMessages(library(lme4))
con <- file("stdin")
lines <- readLines(con)
close(con)
head <- scan(text = lines[1], quiet = TRUE)
p <- head[2]
body <- read.table(text = lines[-1])
y <- body[[1]]
g1 <- factor(body[[2]], levels = seq_len(head[3]) - 1)
g2 <- factor(body[[3]], levels = seq_len(head[4]) - 1)
X <- as.matrix(body[, 3 + seq_len(p), drop = FALSE])
control <- lmerControl(optimizer = "bobyqa", optCtrl = list(rhoend = 1e-12, maxfun = 1e5),
                       check.conv.singular = "ignore")
fit <- lmer(y ~ 0 + X + (1 | g1) + (1 | g2), REML = TRUE, control = control)
vc <- as.data.frame(VarCorr(fit))
out <- c(as.numeric(REMLcrit(fit)), vc$sdcor[vc$grp == "g1"], vc$sdcor[vc$grp == "g2"],
         sigma(fit))
se <- sqrt(diag(as.matrix(vcov(fit))))
for (j in seq_len(p)) out <- c(out, fixef(fit)[j], se[j])
cat(paste(sprintf("%.17g", out), collapse = " "), "\n")
