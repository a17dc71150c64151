//! The order in which the room-aware path visits the regions
//! (docs/floorplans.md, "Rooms"): a closed walk on the region graph that
//! goes once down and once back up every edge of a depth-first spanning
//! tree, leaving each region by the nearest door not yet taken.

use super::Rooms;

/// One step of the tour: in `region`, leave through `door`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Step {
    /// The region the step is in.
    pub region: usize,
    /// The door it leaves by (an index into [`Rooms::doors`]).
    pub door: usize,
}

fn dist(a: [f64; 2], b: [f64; 2]) -> f64 {
    (b[0] - a[0]).hypot(b[1] - a[1])
}

/// The depth-first tour of the region graph from `start` entered at point
/// `at`: from the current region take the door nearest to where the walk
/// stands (straight-line distance between door points) that leads to a
/// region not yet visited; when there is none, go back through the door
/// the region was entered by. Every door of the spanning tree is taken
/// twice, once each way, so the tour has `2 (n - 1)` steps for `n`
/// regions, a region of tree degree `k` occurs `k` times, and the tour is
/// closed: after its last step the walk is in `start` again. Regions that
/// cannot be reached from `start` are left out.
pub fn tour(rooms: &Rooms, start: usize, at: [f64; 2]) -> Vec<Step> {
    let n = rooms.regions.len();
    let mut doors_of: Vec<Vec<usize>> = vec![Vec::new(); n];
    for (k, d) in rooms.doors.iter().enumerate() {
        doors_of[d.regions[0]].push(k);
        doors_of[d.regions[1]].push(k);
    }
    let mut visited = vec![false; n];
    visited[start] = true;
    let mut steps = Vec::with_capacity(2 * n);
    // (region, the door it was entered by, where the walk stands)
    let mut stack: Vec<(usize, Option<usize>, [f64; 2])> = vec![(start, None, at)];
    while let Some(&mut (v, entered, ref mut here)) = stack.last_mut() {
        let next = doors_of[v]
            .iter()
            .copied()
            .filter(|&k| {
                let d = &rooms.doors[k];
                !visited[d.regions[0] + d.regions[1] - v]
            })
            .min_by(|&a, &b| {
                dist(*here, rooms.doors[a].point).total_cmp(&dist(*here, rooms.doors[b].point))
            });
        match next {
            Some(k) => {
                let d = &rooms.doors[k];
                let u = d.regions[0] + d.regions[1] - v;
                *here = d.point;
                visited[u] = true;
                steps.push(Step { region: v, door: k });
                stack.push((u, Some(k), d.point));
            }
            None => {
                stack.pop();
                if let Some(k) = entered {
                    steps.push(Step { region: v, door: k });
                }
            }
        }
    }
    steps
}
