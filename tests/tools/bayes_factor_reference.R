# The reference values of tests/analysis/bayes_factor_test.cpp: R's BayesFactor (Debian's
# r-cran-bayesfactor) for one-sample t statistics, two-sided and directional (delta > 0),
# prior scale sqrt(2)/2. Reads "t n" lines from stdin, prints "t n bf10 bf_plus0".
#   Rscript tests/tools/bayes_factor_reference.R < cases.txt
suppressMessages(library(BayesFactor))
input <- read.table(file("stdin"), col.names = c("t", "n"))
for (i in seq_len(nrow(input))) {
  t <- input$t[i]; n <- input$n[i]
  b2 <- exp(ttest.tstat(t, n, rscale = sqrt(2) / 2)$bf)
  bp <- exp(ttest.tstat(t, n, nullInterval = c(0, Inf), rscale = sqrt(2) / 2)$bf)
  cat(sprintf("%.17g %d %.17g %.17g\n", t, n, b2, bp))
}
