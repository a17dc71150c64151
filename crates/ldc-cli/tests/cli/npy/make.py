"""Write the .npy fixtures of `npy_files_numpy_wrote` (tests/cli/input.rs).

Run once with numpy (`python3 make.py` in this directory); the files are
committed. The same five points are written in every layout numpy's
writer produces: C and Fortran order, float64 and float32, both byte
orders, format versions 1.0, 2.0 and 3.0, and a 1-D array of the first
coordinate. `points.csv` holds the float64 values as text (17 digits) for
the reference value.
"""
import numpy as np
from numpy.lib import format as fmt

x = np.array([[0.1, 0.7], [0.35, 0.2], [0.9, 0.55], [0.6, 0.95], [0.05, 0.4]])
np.savetxt("points.csv", x, delimiter=",", fmt="%.17g")
np.save("c_f8.npy", x)
np.save("f_f8.npy", np.asfortranarray(x))
np.save("c_f4.npy", x.astype("<f4"))
np.save("be_f8.npy", x.astype(">f8"))
np.save("f_be_f4.npy", np.asfortranarray(x.astype(">f4")))
for v in [(2, 0), (3, 0)]:
    with open(f"v{v[0]}.npy", "wb") as f:
        fmt.write_array(f, x, version=v)
np.save("one_d.npy", x[:, 0].copy())
np.savetxt("one_d.csv", x[:, 0], fmt="%.17g")
