//! The integration tests of ldc-coverage, one test binary (one link of the
//! tree) with one module per subject.

mod baselines;
mod closed_forms;
mod floor_plans;
mod monte_carlo;
mod plan_stops;
mod report;
