//! `--density FILE`: a target density for time-fair coverage of the cube
//! (docs/MATH.md section 7.1), read from a CSV whose header is
//! `p1,..,pd,density` and whose rows are the cell centres of a regular grid
//! over `[0,1]^d` (any order) with the density of each cell, piecewise
//! constant. Every problem (header, a field that is not a number, a
//! negative density, all zero, a cell missing or given twice, centres off
//! the grid) is a usage error that names the file and what is wrong.

use crate::CliError;
use ldcurves::fair::DensityGrid;
use std::path::Path;

/// Read and check the density grid of `file` for dimension `d`.
pub fn read(file: &Path, d: usize) -> Result<DensityGrid, CliError> {
    let name = file.display();
    let text = std::fs::read_to_string(file)
        .map_err(|e| CliError::usage(format!("--density {name}: cannot read it: {e}")))?;
    let mut lines = text
        .lines()
        .enumerate()
        .filter(|(_, l)| !l.trim().is_empty() && !l.trim_start().starts_with('#'));
    let want: Vec<String> = (1..=d)
        .map(|i| format!("p{i}"))
        .chain(["density".to_string()])
        .collect();
    let header: Vec<String> = match lines.next() {
        Some((_, l)) => l.split(',').map(|f| f.trim().to_string()).collect(),
        None => {
            return Err(CliError::usage(format!(
                "--density {name}: the file is empty"
            )));
        }
    };
    if header != want {
        return Err(CliError::usage(format!(
            "--density {name}: the header is `{}`; for cube:d={d} it must be `{}`",
            header.join(","),
            want.join(",")
        )));
    }
    let (mut centres, mut values) = (Vec::new(), Vec::new());
    for (i, line) in lines {
        let fields: Vec<&str> = line.split(',').map(str::trim).collect();
        if fields.len() != d + 1 {
            return Err(CliError::usage(format!(
                "--density {name}, line {}: {} fields, expected {} (p1..p{d},density)",
                i + 1,
                fields.len(),
                d + 1
            )));
        }
        let nums: Vec<f64> = fields
            .iter()
            .enumerate()
            .map(|(c, f)| {
                f.parse::<f64>().map_err(|_| {
                    CliError::usage(format!(
                        "--density {name}, line {}, column {}: `{f}` is not a number",
                        i + 1,
                        want[c]
                    ))
                })
            })
            .collect::<Result<_, _>>()?;
        centres.push(nums[..d].to_vec());
        values.push(nums[d]);
    }
    DensityGrid::from_centres(&centres, &values).map_err(|e| {
        CliError::usage(format!(
            "--density {name}: {e} (rows counted from 0 after the header)"
        ))
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn file(name: &str, text: &str) -> std::path::PathBuf {
        let dir = std::env::temp_dir().join(format!("ldc-density-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let f = dir.join(name);
        std::fs::write(&f, text).unwrap();
        f
    }

    #[test]
    fn grids_and_their_problems() {
        let ok = file(
            "ok.csv",
            "p1,p2,density\n0.75,0.25,2\n0.25,0.25,1\n0.25,0.75,0\n0.75,0.75,1\n",
        );
        let g = read(&ok, 2).unwrap();
        assert_eq!(g.shape(), &[2, 2]);
        assert_eq!(g.values(), &[1.0, 0.0, 2.0, 1.0]);
        for (name, text, needle) in [
            ("neg.csv", "p1,density\n0.25,1\n0.75,-1\n", ">= 0"),
            ("zero.csv", "p1,density\n0.25,0\n0.75,0\n", "density 0"),
            (
                "hole.csv",
                "p1,p2,density\n0.25,0.25,1\n0.75,0.75,1\n0.25,0.75,1\n",
                "no row",
            ),
            ("head.csv", "x,y,density\n", "must be `p1,p2,density`"),
            ("nan.csv", "p1,p2,density\n0.25,a,1\n", "not a number"),
        ] {
            let d = if name.starts_with("neg") || name.starts_with("zero") {
                1
            } else {
                2
            };
            let e = read(&file(name, text), d).unwrap_err();
            assert_eq!(e.code, 2, "{name}");
            assert!(e.message.contains(needle), "{name}: {}", e.message);
        }
    }
}
