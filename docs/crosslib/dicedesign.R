# The values DiceDesign's discrepancyCriteria gives for the point sets of
# the cross-library table (docs/crosslib.md): C2, L2, L2star, M2, S2, W2
# and Mix2, each the root D as DiceDesign returns it, under the table's
# names (CD, L2, L2-star, M2, S2, WD, MD). Writes
# values_dicedesign.csv next to this script (rows `kernel,d,form,value`
# after a `#` line naming the version), read by `cargo xtask verify`.
#
# Needs R and the CRAN package DiceDesign (install.packages("DiceDesign")).
# Usage: Rscript dicedesign.R   (from this directory; about a minute:
# DiceDesign's sums are R loops over the 10^6 pairs)
library(DiceDesign)
names_ <- c(C2 = "CD", L2 = "L2", L2star = "L2-star", M2 = "M2", S2 = "S2",
            W2 = "WD", Mix2 = "MD")
out <- file("values_dicedesign.csv", "w")
writeLines(paste0("# DiceDesign ", packageVersion("DiceDesign"), " (R ",
                  getRversion(), ")"), out)
for (d in c(2, 5)) {
  x <- as.matrix(read.csv(sprintf("halton_d%d.csv", d), header = FALSE))
  stopifnot(ncol(x) == d, nrow(x) == 1000)
  v <- discrepancyCriteria(x, type = "all")
  for (k in names(v)) {
    # 17 significant digits: the double read back exactly
    writeLines(sprintf("%s,%d,root,%.17g", names_[[sub("^Dis", "", k)]], d, v[[k]]), out)
  }
}
close(out)
