//! Building the level tables from a density (docs/MATH.md section 7.1): the
//! axes it depends on, its values at the Chebyshev-Lobatto nodes of every
//! cell, the per-cell Chebyshev coefficients, and the accuracy of the
//! interpolant at check points.

use super::error::{TransportError, MAX_DEGREE, MAX_TRANSPORT_AXES};
use super::poly;
use super::table::Tables;
use super::tt::{self, TtTables, MAX_TT_AXES};
use super::{Density, TransportOptions, TransportRoute};
use crate::FairError;
use ldc_core::{Meter, Par};
use nalgebra::SVector;

/// Density evaluations between two budget checks.
const CHUNK: usize = 4096;

fn stop_err(meter: &Meter, used: u64, during: &'static str) -> Result<(), FairError> {
    match meter.check(used) {
        Some(s) => Err(TransportError::Budget {
            stop: s.name(),
            during,
        }
        .into()),
        None => Ok(()),
    }
}

/// Points of the Kronecker sequence `frac(1/2 + k alpha)`,
/// `alpha_i = frac(sqrt(prime_i))`: well spread, deterministic check points.
pub(crate) fn kronecker<const D: usize>(k: usize) -> SVector<f64, D> {
    const PRIMES: [f64; 8] = [2.0, 3.0, 5.0, 7.0, 11.0, 13.0, 17.0, 19.0];
    SVector::from_fn(|i, _| {
        let a = PRIMES[i % 8].sqrt().fract() + (i / 8) as f64 * 0.1234;
        (0.5 + k as f64 * a).fract()
    })
}

/// The axes a function of the point depends on, by sampling
/// ([`ldc_metric::metric::detect_dependence`]).
pub(crate) use ldc_metric::metric::detect_dependence;

/// Validate the options; returns the dependent axes in transport order.
pub(crate) fn plan<const D: usize>(
    density: &dyn Density<D>,
    opts: &TransportOptions,
) -> Result<Vec<usize>, FairError> {
    let opt = |what: &'static str, value: String, valid: &str| -> FairError {
        TransportError::Option {
            what,
            value,
            valid: valid.to_string(),
        }
        .into()
    };
    if opts.grid == 0 || opts.max_grid < opts.grid {
        return Err(opt(
            "grid",
            format!("{} (max_grid {})", opts.grid, opts.max_grid),
            "at least 1 cell per axis, and max_grid >= grid",
        ));
    }
    if opts.degree > MAX_DEGREE {
        return Err(opt(
            "degree",
            opts.degree.to_string(),
            &format!("0..={MAX_DEGREE}"),
        ));
    }
    if !(opts.tol.is_finite() && opts.tol > 0.0) {
        return Err(opt("tol", opts.tol.to_string(), "a finite number > 0"));
    }
    let order: Vec<usize> = match &opts.order {
        Some(o) => {
            let mut seen = vec![false; D];
            for &i in o {
                if i >= D || seen[i] {
                    return Err(opt(
                        "order",
                        format!("{o:?}"),
                        &format!("a permutation of the axes 0..{D}"),
                    ));
                }
                seen[i] = true;
            }
            if o.len() != D {
                return Err(opt(
                    "order",
                    format!("{o:?}"),
                    &format!("a permutation of the axes 0..{D}"),
                ));
            }
            o.clone()
        }
        None => (0..D).collect(),
    };
    let dep: [bool; D] = match &opts.depends {
        Some(list) => {
            let mut d = [false; D];
            for &i in list {
                if i >= D {
                    return Err(opt(
                        "depends",
                        format!("{list:?}"),
                        &format!("0-based axes below {D}"),
                    ));
                }
                d[i] = true;
            }
            d
        }
        None => detect_dependence(|u| vec![density.density(u)]),
    };
    let axes: Vec<usize> = order.into_iter().filter(|&i| dep[i]).collect();
    let max = match opts.route {
        TransportRoute::Tables => MAX_TRANSPORT_AXES,
        _ => MAX_TT_AXES,
    };
    if axes.len() > max {
        let mut depends = axes.clone();
        depends.sort_unstable();
        return Err(TransportError::TooManyAxes { depends, max }.into());
    }
    Ok(axes)
}

/// Check one density value.
fn checked(u: &[f64], v: f64) -> Result<f64, FairError> {
    if v.is_finite() && v >= 0.0 {
        Ok(v)
    } else {
        Err(TransportError::BadDensity {
            point: u.to_vec(),
            value: v,
        }
        .into())
    }
}

/// Node coordinates along one axis of `n` cells, degree `p`: shared
/// Lobatto nodes (`n p + 1`), or the cell centres for `p = 0`.
fn axis_nodes(n: usize, p: usize) -> Vec<f64> {
    let h = 1.0 / n as f64;
    if p == 0 {
        return (0..n).map(|c| (c as f64 + 0.5) * h).collect();
    }
    let loc = poly::lobatto(p);
    let mut x = Vec::with_capacity(n * p + 1);
    for c in 0..n {
        for &s in loc.iter().take(p) {
            x.push((c as f64 + 0.5 * (1.0 + s)) * h);
        }
    }
    x.push(1.0);
    x
}

/// The density at every node of the tensor grid (level order, last level
/// fastest), in parallel chunks with budget checks between them.
fn nodal_values<const D: usize>(
    density: &dyn Density<D>,
    axes: &[usize],
    ns: &[usize],
    p: usize,
    meter: &Meter,
    par: Par,
    used: &mut u64,
) -> Result<Vec<f64>, FairError> {
    let nodes: Vec<Vec<f64>> = ns.iter().map(|&n| axis_nodes(n, p)).collect();
    let sizes: Vec<usize> = nodes.iter().map(Vec::len).collect();
    let total: usize = sizes.iter().product();
    let mut out = vec![0.0; total];
    let point = |flat: usize| -> SVector<f64, D> {
        let mut u = SVector::<f64, D>::repeat(0.5);
        let mut r = flat;
        for l in (0..axes.len()).rev() {
            u[axes[l]] = nodes[l][r % sizes[l]];
            r /= sizes[l];
        }
        u
    };
    for (ci, chunk) in out.chunks_mut(CHUNK).enumerate() {
        stop_err(meter, *used, "evaluating the density at the table nodes")?;
        let first = ci * CHUNK;
        let eval = |(j, o): (usize, &mut f64)| -> Result<(), FairError> {
            let u = point(first + j);
            *o = checked(u.as_slice(), density.density(&u))?;
            Ok(())
        };
        if par.is_parallel() {
            par.install(|| ldc_core::par::try_for_each_mut(chunk, |j, o| eval((j, o))))
                .map_err(|e| FairError::Numerical(e.to_string()))??;
        } else {
            chunk.iter_mut().enumerate().try_for_each(eval)?;
        }
        *used += chunk.len() as u64;
    }
    Ok(out)
}

/// Per-cell Chebyshev coefficients `[cells][K]` from the nodal grid.
fn cell_coefficients(nodal: &[f64], ns: &[usize], p: usize) -> Vec<f64> {
    let m = ns.len();
    let pp = p + 1;
    let sizes: Vec<usize> = ns
        .iter()
        .map(|&n| if p == 0 { n } else { n * p + 1 })
        .collect();
    let cells: usize = ns.iter().product();
    let per = pp.pow(m as u32);
    let mut out = vec![0.0; cells * per];
    let mut block = vec![0.0; per];
    let mut line = vec![0.0; pp];
    let mut coef = vec![0.0; pp];
    let dct = poly::coefficient_matrix(p);
    // Offsets of the (p+1)^m nodes of a cell from its first node.
    let offsets: Vec<usize> = (0..per)
        .map(|k| {
            let (mut flat, mut r, mut stride) = (0, k, 1);
            for l in (0..m).rev() {
                flat += (r % pp) * stride;
                r /= pp;
                stride *= sizes[l];
            }
            flat
        })
        .collect();
    let mut cidx = vec![0; m];
    for cell in 0..cells {
        // Cell multi-index (last level fastest) and its first node.
        let mut r = cell;
        for l in (0..m).rev() {
            cidx[l] = r % ns[l];
            r /= ns[l];
        }
        let base_node = (0..m).fold(0, |acc, l| acc * sizes[l] + cidx[l] * p.max(1));
        for (b, off) in block.iter_mut().zip(&offsets) {
            *b = nodal[base_node + off];
        }
        // DCT along each level's index in turn.
        for l in 0..m {
            let stride = pp.pow((m - 1 - l) as u32);
            for base in 0..per {
                if !(base / stride).is_multiple_of(pp) {
                    continue;
                }
                for (j, v) in line.iter_mut().enumerate() {
                    *v = block[base + j * stride];
                }
                poly::apply(&dct, &line, &mut coef);
                for (j, v) in coef.iter().enumerate() {
                    block[base + j * stride] = *v;
                }
            }
        }
        out[cell * per..(cell + 1) * per].copy_from_slice(&block);
    }
    out
}

/// Tables at `ns` cells per level and degree `p`.
pub(crate) fn tables_at<const D: usize>(
    density: &dyn Density<D>,
    axes: &[usize],
    ns: &[usize],
    opts: &TransportOptions,
    meter: &Meter,
    used: &mut u64,
) -> Result<(Tables, f64), FairError> {
    let p = opts.degree;
    let pp = p + 1;
    let m = axes.len();
    let cells: usize = ns.iter().product();
    let entries = cells * pp.pow(m as u32) * 3;
    if entries > opts.max_entries {
        return Err(TransportError::TooLarge {
            entries,
            limit: opts.max_entries,
        }
        .into());
    }
    let nodal = nodal_values(density, axes, ns, p, meter, opts.par, used)?;
    if nodal.iter().all(|&v| v == 0.0) {
        return Err(TransportError::ZeroMass.into());
    }
    let full = cell_coefficients(&nodal, ns, p);
    let (tables, mass) = Tables::from_coefficients(p, axes, ns, full);
    if !(mass > 0.0 && mass.is_finite()) {
        return Err(TransportError::ZeroMass.into());
    }
    Ok((tables, mass))
}

/// Accuracy of the tables: `max |rho~ - rho / mass|` at Kronecker check
/// points (`rho~` has mass 1, so this is relative to the mean density), and
/// the first point where `rho~ <= 0 < rho`, if any.
pub(crate) type Check = (f64, usize, Option<(Vec<f64>, f64, f64)>);

pub(crate) fn accuracy<const D: usize>(
    density: &dyn Density<D>,
    tables: &Tables,
    axes: &[usize],
    mass: f64,
    meter: &Meter,
    used: &mut u64,
) -> Result<Check, FairError> {
    let cells: usize = tables.levels.iter().map(|l| l.n).product();
    let count = (4 * cells).clamp(4096, 1 << 18);
    let mut worst = 0.0_f64;
    let mut negative = None;
    let mut z = vec![0.0; axes.len()];
    for k in 0..count {
        if k % CHUNK == 0 {
            stop_err(meter, *used, "checking the accuracy of the density tables")?;
        }
        let u = kronecker::<D>(k + 17);
        let exact = checked(u.as_slice(), density.density(&u))? / mass;
        for (zl, &a) in z.iter_mut().zip(axes) {
            *zl = u[a];
        }
        let approx = tables.density(&z);
        worst = worst.max((approx - exact).abs());
        let positive = approx > 0.0;
        if negative.is_none() && exact > 0.0 && !positive {
            negative = Some((u.iter().copied().collect(), approx * mass, exact * mass));
        }
        *used += 1;
    }
    Ok((worst, count, negative))
}

/// The tensor-train tables of the density on `axes` (docs/MATH.md section
/// 7.4): its values at the points the cross asks for (the other axes at
/// 1/2), in parallel chunks with budget checks between them.
pub(crate) fn tensor_train<const D: usize>(
    density: &dyn Density<D>,
    axes: &[usize],
    opts: &TransportOptions,
    meter: &Meter,
    used: &mut u64,
) -> Result<(TtTables, f64), FairError> {
    let mut f = |pts: &[Vec<f64>]| -> Result<Vec<f64>, FairError> {
        let mut out = vec![0.0; pts.len()];
        for (ci, chunk) in out.chunks_mut(CHUNK).enumerate() {
            stop_err(meter, *used, "sampling the density for its tensor train")?;
            let first = ci * CHUNK;
            let eval = |(j, o): (usize, &mut f64)| -> Result<(), FairError> {
                let mut u = SVector::<f64, D>::repeat(0.5);
                for (&a, &z) in axes.iter().zip(&pts[first + j]) {
                    u[a] = z;
                }
                *o = checked(u.as_slice(), density.density(&u))?;
                Ok(())
            };
            if opts.par.is_parallel() {
                opts.par
                    .install(|| ldc_core::par::try_for_each_mut(chunk, |j, o| eval((j, o))))
                    .map_err(|e| FairError::Numerical(e.to_string()))??;
            } else {
                chunk.iter_mut().enumerate().try_for_each(eval)?;
            }
            *used += chunk.len() as u64;
        }
        Ok(out)
    };
    tt::build(&mut f, axes, opts.degree, &opts.tt)
}
