# The reference values of tests/analysis/stats/t_test_tails_test.cpp: R's t.test (base R,
# package stats), one sample against mu, each alternative. Reads cases from stdin, one a
# line: "mu x1 x2 ... xn". Prints per case "t df p_two p_greater p_less".
#   Rscript tests/tools/t_test_reference.R < cases.txt
for (line in readLines(file("stdin"))) {
  v <- as.numeric(strsplit(trimws(line), "[[:space:]]+")[[1]])
  mu <- v[1]; x <- v[-1]
  two <- t.test(x, mu = mu, alternative = "two.sided")
  gt <- t.test(x, mu = mu, alternative = "greater")$p.value
  lt <- t.test(x, mu = mu, alternative = "less")$p.value
  cat(sprintf("%.17g %.17g %.17g %.17g %.17g\n", two$statistic, two$parameter, two$p.value,
              gt, lt))
}
