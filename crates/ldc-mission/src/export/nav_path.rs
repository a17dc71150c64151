//! `nav_msgs/Path` as YAML (ROS 2 field names, as `ros2 topic echo` and
//! Nav2's tools read them): `header {stamp {sec, nanosec}, frame_id}` and
//! `poses[]` of `geometry_msgs/PoseStamped`, the heading `psi` as the
//! quaternion `(0, 0, sin(psi/2), cos(psi/2))` (a rotation about `z`), each
//! pose stamped with the row's time (docs/missions.md section 7.2).
//! Positions are the path's map coordinates, which for a floor plan read
//! from a ROS map YAML already include its `origin` and `resolution`.

use super::Track;
use crate::error::MissionError;
use crate::geom::angle_diff;
use serde::{Deserialize, Serialize};

/// `builtin_interfaces/Time`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct Time {
    /// Whole seconds.
    pub sec: i64,
    /// Nanoseconds in `[0, 1e9)`.
    pub nanosec: u32,
}

impl Time {
    /// The stamp of `t` seconds (rounded to the nanosecond).
    pub fn from_secs(t: f64) -> Self {
        let ns = (t * 1e9).round() as i128;
        Time {
            sec: ns.div_euclid(1_000_000_000) as i64,
            nanosec: ns.rem_euclid(1_000_000_000) as u32,
        }
    }

    /// Seconds.
    pub fn secs(&self) -> f64 {
        self.sec as f64 + self.nanosec as f64 * 1e-9
    }
}

/// `std_msgs/Header`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Header {
    /// Time stamp.
    pub stamp: Time,
    /// Coordinate frame.
    pub frame_id: String,
}

/// `geometry_msgs/Point`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Point {
    /// x.
    pub x: f64,
    /// y.
    pub y: f64,
    /// z.
    pub z: f64,
}

/// `geometry_msgs/Quaternion`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Quaternion {
    /// x.
    pub x: f64,
    /// y.
    pub y: f64,
    /// z.
    pub z: f64,
    /// w.
    pub w: f64,
}

impl Quaternion {
    /// The rotation by `psi` about `z`.
    pub fn yaw(psi: f64) -> Self {
        Quaternion {
            x: 0.0,
            y: 0.0,
            z: (0.5 * psi).sin(),
            w: (0.5 * psi).cos(),
        }
    }

    /// The yaw of a rotation about `z`.
    pub fn to_yaw(&self) -> f64 {
        2.0 * self.z.atan2(self.w)
    }
}

/// `geometry_msgs/Pose`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Pose {
    /// Position.
    pub position: Point,
    /// Orientation.
    pub orientation: Quaternion,
}

/// `geometry_msgs/PoseStamped`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct PoseStamped {
    /// Header.
    pub header: Header,
    /// Pose.
    pub pose: Pose,
}

/// `nav_msgs/Path`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct NavPath {
    /// Header (stamped at the first pose).
    pub header: Header,
    /// Poses.
    pub poses: Vec<PoseStamped>,
}

/// The rows of `track` plus, with `ds`, points every `ds` of chord length
/// between them (positions linear, heading by the shorter way, time linear
/// in length); every row of the track stays a pose.
pub fn resample(track: &Track, ds: Option<f64>) -> Track {
    let Some(ds) = ds else {
        return track.clone();
    };
    let mut out = Track {
        x: vec![],
        heading: vec![],
        t: track.t.as_ref().map(|_| vec![]),
        v: track.v.as_ref().map(|_| vec![]),
    };
    let n = track.len();
    for k in 0..n {
        let steps = if k + 1 < n {
            let (a, b) = (track.x[k], track.x[k + 1]);
            ((b[0] - a[0]).hypot(b[1] - a[1]) / ds).ceil().max(1.0) as usize
        } else {
            1
        };
        for i in 0..steps {
            let f = i as f64 / steps as f64;
            let j = (k + 1).min(n - 1);
            let lerp = |a: f64, b: f64| a + f * (b - a);
            let (a, b) = (track.x[k], track.x[j]);
            out.x.push([lerp(a[0], b[0]), lerp(a[1], b[1])]);
            let (ha, hb) = (track.heading[k], track.heading[j]);
            let h = if track.t.is_some() {
                ha + f * angle_diff(ha, hb)
            } else {
                ha
            };
            out.heading.push(h);
            if let (Some(t), Some(o)) = (&track.t, out.t.as_mut()) {
                o.push(lerp(t[k], t[j]));
            }
            if let (Some(v), Some(o)) = (&track.v, out.v.as_mut()) {
                o.push(lerp(v[k], v[j]));
            }
        }
    }
    out
}

/// The `nav_msgs/Path` of `track` in frame `frame_id` (stamps from `t`, or
/// zero for an untimed polyline).
pub fn nav_path(track: &Track, frame_id: &str, ds: Option<f64>) -> Result<NavPath, MissionError> {
    track.check()?;
    if let Some(d) = ds
        && !(d.is_finite() && d > 0.0)
    {
        return Err(MissionError::InvalidOption {
            name: "ds",
            value: d,
            valid: "the pose spacing must be a finite length > 0",
        });
    }
    let r = resample(track, ds);
    let stamp = |k: usize| Time::from_secs(r.t.as_ref().map_or(0.0, |t| t[k]));
    let header = |k: usize| Header {
        stamp: stamp(k),
        frame_id: frame_id.to_string(),
    };
    let poses = (0..r.len())
        .map(|k| PoseStamped {
            header: header(k),
            pose: Pose {
                position: Point {
                    x: r.x[k][0],
                    y: r.x[k][1],
                    z: 0.0,
                },
                orientation: Quaternion::yaw(r.heading[k]),
            },
        })
        .collect();
    Ok(NavPath {
        header: header(0),
        poses,
    })
}

/// The YAML text of a path.
pub fn to_yaml(p: &NavPath) -> Result<String, MissionError> {
    serde_yaml_ng::to_string(p).map_err(|e| MissionError::Export(format!("YAML: {e}")))
}

/// Read a path back from its YAML text.
pub fn from_yaml(text: &str) -> Result<NavPath, MissionError> {
    serde_yaml_ng::from_str(text).map_err(|e| MissionError::Export(format!("YAML: {e}")))
}
