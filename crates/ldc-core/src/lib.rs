//! Building blocks shared by every `ldcurves` crate.
//!
//! This crate sits at the bottom of the workspace and changes slowly. It holds
//! the pieces several concerns need and that must be written once:
//!
//! * [`Boundary`]: the per-axis boundary rule (wrap or reflect), shared by
//!   unit-cube curves and metrics.
//! * [`Par`]: explicit parallelism control (sequential, or rayon with `n`
//!   threads), in the style of faer's `Par`.
//! * [`Dd`]: double-double arithmetic (about 106 bits), used where plain
//!   `f64` would lose digits: positions on very long curves, and the final
//!   combination of discrepancy sums.
//! * [`Budget`]: limits (time, work, cancellation) for every long
//!   computation, and the [`Meter`] that checks them.
//! * [`search`]: the one best-first branch and bound of the workspace (a
//!   problem gives bounds and expansions; the driver owns order, batches,
//!   pruning, budget and thread-count independence) and the extended line
//!   its boxes live on.
//! * [`sum`]: compensated (Neumaier) and double-double accumulators with a
//!   deterministic reduction order.
//!
//! ```
//! use ldc_core::{Dd, Par};
//! // 0.1 + 0.2 - 0.3 is not zero in f64, but it is (to ~1e-33) in double-double.
//! let x = Dd::from(0.1) + Dd::from(0.2) - Dd::from(0.3);
//! assert!(x.to_f64().abs() < 1e-16);
//! assert_eq!(Par::Seq.threads(), 1);
//! ```
#![warn(missing_docs)]

mod boundary;
mod budget;
mod dd;
pub mod exact;
pub mod par;
mod rows;
pub mod simd;
pub mod sum;

pub use boundary::{Boundary, BoundaryParseError, BOUNDARY_NAMES};
pub use budget::{Budget, BudgetError, Meter, Stop};
pub use dd::{floor_fast, floor_small, round_down_half, split, split_bits, two_prod, two_sum, Dd};
pub mod geom;
pub mod search;
pub use par::{Par, ParError};
pub use rows::{curve_jumps, ArcLengthError};
