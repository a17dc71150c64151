//! QGroundControl `.plan` files (JSON; the format QGroundControl writes and
//! MAVSDK's `MissionRaw.import_qgroundcontrol_mission` reads): `fileType
//! "Plan"`, `version 1`, `groundStation`, a `mission` (version 2) with
//! `firmwareType`, `vehicleType`, `cruiseSpeed`, `hoverSpeed`,
//! `plannedHomePosition` and its `items`, a `geoFence` (version 2) with
//! the area as an inclusion polygon and the obstacles as exclusion
//! polygons, and `rallyPoints` (version 2), which MAVSDK's importer
//! requires. Items (docs/missions.md section 7.3): `MAV_CMD_NAV_TAKEOFF`
//! (22), `MAV_CMD_DO_CHANGE_SPEED` (178), one `MAV_CMD_NAV_WAYPOINT` (16)
//! per vertex in frame 3 (`MAV_FRAME_GLOBAL_RELATIVE_ALT`), and
//! `MAV_CMD_NAV_RETURN_TO_LAUNCH` (20).

use super::{Origin, Track};
use crate::error::MissionError;
use serde::{Deserialize, Serialize};

/// `MAV_CMD_NAV_WAYPOINT`.
pub const NAV_WAYPOINT: u16 = 16;
/// `MAV_CMD_NAV_RETURN_TO_LAUNCH`.
pub const NAV_RTL: u16 = 20;
/// `MAV_CMD_NAV_TAKEOFF`.
pub const NAV_TAKEOFF: u16 = 22;
/// `MAV_CMD_DO_CHANGE_SPEED`.
pub const DO_CHANGE_SPEED: u16 = 178;
/// `MAV_FRAME_MISSION` (commands without a position).
pub const FRAME_MISSION: u8 = 2;
/// `MAV_FRAME_GLOBAL_RELATIVE_ALT`.
pub const FRAME_GLOBAL_RELATIVE_ALT: u8 = 3;

/// The autopilot, with its `MAV_AUTOPILOT` value and mission capacity.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Firmware {
    /// ArduPilot (`MAV_AUTOPILOT_ARDUPILOTMEGA` = 3).
    ArduPilot,
    /// PX4 (`MAV_AUTOPILOT_PX4` = 12).
    Px4,
}

impl Firmware {
    /// `MAV_AUTOPILOT`.
    pub fn mav_autopilot(self) -> u8 {
        match self {
            Firmware::ArduPilot => 3,
            Firmware::Px4 => 12,
        }
    }

    /// Mission items the firmware stores by default: ArduPilot 718 (boards
    /// with the mission in a 16 kB FRAM/EEPROM, 15 bytes a command, as its
    /// documentation gives), PX4 2000 (`NUM_MISSIONS_SUPPORTED` of its
    /// dataman).
    pub fn max_items(self) -> usize {
        match self {
            Firmware::ArduPilot => 718,
            Firmware::Px4 => 2000,
        }
    }
}

/// The vehicle, with its `MAV_TYPE` value.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Vehicle {
    /// `MAV_TYPE_FIXED_WING` = 1.
    FixedWing,
    /// `MAV_TYPE_QUADROTOR` = 2.
    Multirotor,
    /// `MAV_TYPE_GROUND_ROVER` = 10.
    Rover,
}

impl Vehicle {
    /// `MAV_TYPE`.
    pub fn mav_type(self) -> u8 {
        match self {
            Vehicle::FixedWing => 1,
            Vehicle::Multirotor => 2,
            Vehicle::Rover => 10,
        }
    }
}

/// One `SimpleItem` of the mission.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase")]
pub struct SimpleItem {
    /// Continue to the next item by itself.
    pub auto_continue: bool,
    /// `MAV_CMD`.
    pub command: u16,
    /// 1-based item number (QGroundControl's jump target).
    pub do_jump_id: u32,
    /// `MAV_FRAME`.
    pub frame: u8,
    /// The seven parameters (`null` for NaN, as QGroundControl writes it).
    pub params: [Option<f64>; 7],
    /// Always `SimpleItem`.
    #[serde(rename = "type")]
    pub kind: String,
}

/// The `mission` object.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase")]
pub struct Mission {
    /// Cruise speed of fixed-wing vehicles, m/s.
    pub cruise_speed: f64,
    /// `MAV_AUTOPILOT`.
    pub firmware_type: u8,
    /// Hover speed of multirotors, m/s.
    pub hover_speed: f64,
    /// The items.
    pub items: Vec<SimpleItem>,
    /// `[lat, lon, alt]` of home (the map origin).
    pub planned_home_position: [f64; 3],
    /// `MAV_TYPE`.
    pub vehicle_type: u8,
    /// Always 2.
    pub version: u32,
}

/// A fence polygon.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct FencePolygon {
    /// Inside allowed (`true`) or forbidden.
    pub inclusion: bool,
    /// `[lat, lon]` vertices.
    pub polygon: Vec<[f64; 2]>,
    /// Always 1.
    pub version: u32,
}

/// The `geoFence` object.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct GeoFence {
    /// Circles (none).
    pub circles: Vec<serde_json::Value>,
    /// Polygons.
    pub polygons: Vec<FencePolygon>,
    /// Always 2.
    pub version: u32,
}

/// The `rallyPoints` object.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct RallyPoints {
    /// `[lat, lon, alt]` points (none).
    pub points: Vec<[f64; 3]>,
    /// Always 2.
    pub version: u32,
}

/// A `.plan` file.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase")]
pub struct Plan {
    /// Always `Plan`.
    pub file_type: String,
    /// The fence.
    pub geo_fence: GeoFence,
    /// Who wrote it.
    pub ground_station: String,
    /// The mission.
    pub mission: Mission,
    /// Rally points.
    pub rally_points: RallyPoints,
    /// Always 1.
    pub version: u32,
}

/// The area and its obstacles, as polygons in map coordinates.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Fence {
    /// The area to cover (inclusion polygon), if any.
    pub inclusion: Option<Vec<[f64; 2]>>,
    /// Obstacles (exclusion polygons).
    pub exclusions: Vec<Vec<[f64; 2]>>,
}

/// What the plan is for.
#[derive(Clone, Debug, PartialEq)]
pub struct PlanOptions {
    /// The autopilot.
    pub firmware: Firmware,
    /// The vehicle.
    pub vehicle: Vehicle,
    /// Flight altitude above home, metres (frame 3).
    pub altitude: f64,
    /// Speed for `DO_CHANGE_SPEED`, `cruiseSpeed` and `hoverSpeed` (m/s).
    pub speed: f64,
    /// Most items accepted (default: the firmware's capacity).
    pub max_items: Option<usize>,
}

/// Items beside the waypoints: takeoff, speed, return to launch.
pub const EXTRA_ITEMS: usize = 3;

fn item(k: usize, command: u16, frame: u8, params: [Option<f64>; 7]) -> SimpleItem {
    SimpleItem {
        auto_continue: true,
        command,
        do_jump_id: k as u32 + 1,
        frame,
        params,
        kind: "SimpleItem".into(),
    }
}

/// The plan of `track` at `origin`: one waypoint per row.
pub fn plan(
    track: &Track,
    origin: &Origin,
    fence: &Fence,
    o: &PlanOptions,
) -> Result<Plan, MissionError> {
    track.check()?;
    let needed = track.len() + EXTRA_ITEMS;
    let cap = o.max_items.unwrap_or(o.firmware.max_items());
    if needed > cap {
        return Err(MissionError::Export(format!(
            "the plan needs {needed} mission items ({} waypoints + takeoff, speed change and return), more than the {cap} that {} stores; thin the path (fewer vertices), split it with `ldc split`, or raise --max-items if your board stores more",
            track.len(),
            match o.firmware {
                Firmware::ArduPilot => "ArduPilot",
                Firmware::Px4 => "PX4",
            }
        )));
    }
    let frame = origin.frame();
    let geo = |p: [f64; 2]| frame.to_wgs84(p[0], p[1]);
    let alt = Some(o.altitude);
    let (lat0, lon0) = geo(track.x[0]);
    let mut items = vec![item(
        0,
        NAV_TAKEOFF,
        FRAME_GLOBAL_RELATIVE_ALT,
        [
            Some(0.0),
            Some(0.0),
            Some(0.0),
            None,
            Some(lat0),
            Some(lon0),
            alt,
        ],
    )];
    items.push(item(
        1,
        DO_CHANGE_SPEED,
        FRAME_MISSION,
        [
            Some(1.0),
            Some(o.speed),
            Some(-1.0),
            Some(0.0),
            Some(0.0),
            Some(0.0),
            Some(0.0),
        ],
    ));
    for p in &track.x {
        let (lat, lon) = geo(*p);
        let k = items.len();
        items.push(item(
            k,
            NAV_WAYPOINT,
            FRAME_GLOBAL_RELATIVE_ALT,
            [
                Some(0.0),
                Some(0.0),
                Some(0.0),
                None,
                Some(lat),
                Some(lon),
                alt,
            ],
        ));
    }
    let k = items.len();
    items.push(item(k, NAV_RTL, FRAME_MISSION, [Some(0.0); 7]));
    let poly = |ring: &Vec<[f64; 2]>, inclusion| FencePolygon {
        inclusion,
        polygon: ring
            .iter()
            .map(|p| {
                let (lat, lon) = geo(*p);
                [lat, lon]
            })
            .collect(),
        version: 1,
    };
    let mut polygons: Vec<FencePolygon> = fence.inclusion.iter().map(|r| poly(r, true)).collect();
    polygons.extend(fence.exclusions.iter().map(|r| poly(r, false)));
    Ok(Plan {
        file_type: "Plan".into(),
        geo_fence: GeoFence {
            circles: vec![],
            polygons,
            version: 2,
        },
        ground_station: "QGroundControl".into(),
        mission: Mission {
            cruise_speed: o.speed,
            firmware_type: o.firmware.mav_autopilot(),
            hover_speed: o.speed,
            items,
            planned_home_position: [origin.lat, origin.lon, origin.altitude()],
            vehicle_type: o.vehicle.mav_type(),
            version: 2,
        },
        rally_points: RallyPoints {
            points: vec![],
            version: 2,
        },
        version: 1,
    })
}

impl Plan {
    /// The local positions of the waypoints (command 16), in order.
    pub fn waypoints(&self, origin: &Origin) -> Vec<[f64; 2]> {
        self.mission
            .items
            .iter()
            .filter(|i| i.command == NAV_WAYPOINT)
            .filter_map(|i| match (i.params[4], i.params[5]) {
                (Some(lat), Some(lon)) => {
                    let (e, n) = origin.to_local(lat, lon);
                    Some([e, n])
                }
                _ => None,
            })
            .collect()
    }
}
