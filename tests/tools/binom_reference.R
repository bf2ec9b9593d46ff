# The reference values of tests/analysis/stats/binomial_test.cpp: R's binom.test (base R,
# package stats). Reads "x n p0 conf" lines from stdin (x successes of n trials, the null
# proportion p0, the interval's confidence) and prints one line per case:
# "x n p0 conf low high p_two p_greater p_less", the two-sided Clopper-Pearson interval
# and the p value of each alternative.
#   Rscript tests/tools/binom_reference.R < cases.txt
input <- read.table(file("stdin"), col.names = c("x", "n", "p0", "conf"))
for (i in seq_len(nrow(input))) {
  x <- input$x[i]; n <- input$n[i]; p0 <- input$p0[i]; conf <- input$conf[i]
  two <- binom.test(x, n, p0, alternative = "two.sided", conf.level = conf)
  gt <- binom.test(x, n, p0, alternative = "greater")$p.value
  lt <- binom.test(x, n, p0, alternative = "less")$p.value
  cat(sprintf("%d %d %.17g %.17g %.17g %.17g %.17g %.17g %.17g\n", x, n, p0, conf,
              two$conf.int[1], two$conf.int[2], two$p.value, gt, lt))
}
