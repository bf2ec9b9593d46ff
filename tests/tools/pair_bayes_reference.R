# The reference values of tests/analysis/study/pair_bayes_test.cpp: each pair's JZS Bayes
# factors from the participants' shares themselves, with R's BayesFactor (ttestBF, one
# sample against mu = 0.5, rscale sqrt(2)/2; BF+0 with nullInterval = c(0, Inf)), and the
# two-tailed t test (t.test). Reads "x1 x2 ... xn" lines from stdin, prints per line
# "bf10 bf_plus0 t p_two".
#   Rscript tests/tools/pair_bayes_reference.R < shares.txt
suppressMessages(library(BayesFactor))
for (line in readLines(file("stdin"))) {
  x <- as.numeric(strsplit(trimws(line), "[[:space:]]+")[[1]])
  b2 <- extractBF(ttestBF(x, mu = 0.5, rscale = sqrt(2) / 2))$bf
  bp <- extractBF(ttestBF(x, mu = 0.5, rscale = sqrt(2) / 2, nullInterval = c(0, Inf)))$bf[1]
  tt <- t.test(x, mu = 0.5)
  cat(sprintf("%.17g %.17g %.17g %.17g\n", b2, bp, tt$statistic, tt$p.value))
}
