// The values SSJ's discrepancy classes (umontreal.ssj.discrepancy) give
// for the point sets of the cross-library table (docs/crosslib.md):
// DiscL2Star (L2-star), DiscL2Unanchored (L2), DiscL2Symmetric (S2) and
// DiscL2Hickernell (the modified L2, anchored at 1), each the root D as
// SSJ returns it (SSJ returns 0 or -1 where its D^2 came out negative).
// SSJ's Palpha is the lattice formula (a single sum over the points, valid
// only for a lattice) and is not applied to these sets. Writes
// values_ssj.csv next to this file (rows `kernel,d,form,value` after a `#`
// line), read by `cargo xtask verify`.
//
// Needs SSJ on the class path (Maven: ca.umontreal.iro.simul:ssj).
// Usage, from this directory:
//   javac -cp ssj.jar SsjScores.java && java -cp ssj.jar:. SsjScores SSJ_VERSION
import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Files;
import java.nio.file.Paths;
import java.util.List;
import umontreal.ssj.discrepancy.DiscL2Hickernell;
import umontreal.ssj.discrepancy.DiscL2Star;
import umontreal.ssj.discrepancy.DiscL2Symmetric;
import umontreal.ssj.discrepancy.DiscL2Unanchored;

public class SsjScores {
    static double[][] read(String path) throws IOException {
        List<String> lines = Files.readAllLines(Paths.get(path));
        double[][] x = new double[lines.size()][];
        for (int i = 0; i < x.length; i++) {
            String[] f = lines.get(i).split(",");
            x[i] = new double[f.length];
            for (int k = 0; k < f.length; k++) {
                x[i][k] = Double.parseDouble(f[k]);
            }
        }
        return x;
    }

    public static void main(String[] args) throws IOException {
        try (PrintWriter out = new PrintWriter("values_ssj.csv")) {
            out.println("# SSJ " + (args.length > 0 ? args[0] : "(version not given)"));
            for (int d : new int[] {2, 5}) {
                double[][] x = read("halton_d" + d + ".csv");
                int n = x.length;
                // %.17g: the double read back exactly
                out.printf("L2-star,%d,root,%.17g%n", d, new DiscL2Star(x, n, d).compute());
                out.printf("L2,%d,root,%.17g%n", d, new DiscL2Unanchored(x, n, d).compute());
                out.printf("S2,%d,root,%.17g%n", d, new DiscL2Symmetric(x, n, d).compute());
                out.printf("M2,%d,root,%.17g%n", d, new DiscL2Hickernell(x, n, d).compute());
            }
        }
    }
}
