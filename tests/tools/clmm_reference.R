# The reference values of tests/analysis/stats/clmm_test.cpp: ordinal::clmm (Debian's
# r-cran-ordinal) for ratings on K ordered categories with the logit link and crossed
# random intercepts, fitted by the Laplace approximation (nAGQ = 1), as
# analysis/stats/clmm.h does. Reads a case file from stdin:
#   first line "n K p levels1 levels2", then n lines "y group1 group2 x_1 ... x_p"
# (y in 1..K, groups 0-based, no intercept column), and prints one line
#   "loglik sd1 sd2 theta_1 se_1 ... theta_{K-1} se_{K-1} beta_1 se_1 ... beta_p se_p"
# with the optimiser run to a tight gradient tolerance, so that the optimum is compared.
#   Rscript tests/tools/clmm_reference.R < case.txt
suppressMessages(library(ordinal))
con <- file("stdin")
lines <- readLines(con)
close(con)
head <- scan(text = lines[1], quiet = TRUE)
K <- head[2]
p <- head[3]
body <- read.table(text = lines[-1])
y <- factor(body[[1]], levels = seq_len(K), ordered = TRUE)
g1 <- factor(body[[2]], levels = seq_len(head[4]) - 1)
g2 <- factor(body[[3]], levels = seq_len(head[5]) - 1)
X <- as.matrix(body[, 3 + seq_len(p), drop = FALSE])
fit <- clmm(y ~ X + (1 | g1) + (1 | g2), link = "logit", Hess = TRUE, nAGQ = 1,
            control = clmm.control(gradTol = 1e-10, maxIter = 1000))
se <- sqrt(diag(vcov(fit)))
out <- c(as.numeric(logLik(fit)), fit$ST$g1[1], fit$ST$g2[1])
for (j in seq_len(K - 1)) out <- c(out, fit$alpha[j], se[j])
for (j in seq_len(p)) out <- c(out, fit$beta[j], se[K - 1 + j])
cat(paste(sprintf("%.17g", out), collapse = " "), "\n")
