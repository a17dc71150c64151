//! Robot arms from URDF files (`urdf:FILE`, docs/robots.md): the arm as a
//! Python object for `ldcurves.Metric.from_urdf` (its joints, topology,
//! the joints its metric depends on, and the tensor at a point).

use crate::convert::value_error;
use ldcurves::metric::{with_dim, Metric, Space, UrdfArm};
use nalgebra::SVector;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;

/// A robot arm read from a URDF file.
#[pyclass(frozen, name = "UrdfArm", module = "ldcurves._ldcurves")]
pub struct PyUrdfArm {
    arm: UrdfArm,
    depends: Vec<usize>,
}

#[pymethods]
impl PyUrdfArm {
    /// Read `spec` (`urdf:FILE[,base=LINK,tip=LINK,armature=A]`).
    #[new]
    fn new(spec: &str) -> PyResult<Self> {
        let arm = match spec.parse::<Space>().map_err(value_error)? {
            Space::Urdf(a) => a,
            other => {
                return Err(PyValueError::new_err(format!(
                    "{other} is not a urdf:FILE space"
                )));
            }
        };
        let depends =
            with_dim!(arm.dof(), D <= 7 => arm.typed::<D>().map(|a| a.depends().to_vec()))
                .map_err(value_error)?
                .map_err(value_error)?;
        Ok(PyUrdfArm { arm, depends })
    }

    /// The specification.
    #[getter]
    fn spec(&self) -> String {
        self.arm.spec()
    }

    /// Number of movable joints.
    #[getter]
    fn dim(&self) -> usize {
        self.arm.dof()
    }

    /// `"wrap"` (continuous) or `"reflect"` (revolute, prismatic) per joint.
    #[getter]
    fn topology(&self) -> Vec<&'static str> {
        self.arm
            .chain()
            .joints
            .iter()
            .map(|j| match j.kind {
                ldcurves::robot::JointKind::Continuous => "wrap",
                _ => "reflect",
            })
            .collect()
    }

    /// `(name, type, lower, upper)` of every movable joint, base to tip.
    #[getter]
    fn joints(&self) -> Vec<(String, &'static str, f64, f64)> {
        self.arm
            .chain()
            .joints
            .iter()
            .map(|j| (j.name.clone(), j.kind.name(), j.lower, j.upper))
            .collect()
    }

    /// The 0-based joints the metric depends on (detected).
    #[getter]
    fn depends(&self) -> Vec<usize> {
        self.depends.clone()
    }

    /// The metric tensor `g(p) = D M(q(p)) D` at `p` in `[0, 1]^dim`
    /// (checked: the point's range and the tensor).
    fn tensor(&self, p: Vec<f64>) -> PyResult<Vec<Vec<f64>>> {
        let d = self.arm.dof();
        if p.len() != d {
            return Err(PyValueError::new_err(format!(
                "p has {} coordinates: the arm has {d} joints",
                p.len()
            )));
        }
        with_dim!(d, D <= 7 => {
            let arm = self.arm.typed::<D>().map_err(value_error)?;
            let g = arm
                .checked_tensor(&SVector::<f64, D>::from_column_slice(&p))
                .map_err(value_error)?;
            Ok((0..D).map(|i| (0..D).map(|j| g[(i, j)]).collect()).collect())
        })
        .map_err(value_error)?
    }
}

/// Register the class.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<PyUrdfArm>()?;
    Ok(())
}
