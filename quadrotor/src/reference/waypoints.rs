//! The waypoint table (t, x, y, z, ψ) and its CSV text form.
//!
//! One waypoint per line, five comma-separated numbers `t, x, y, z, psi` (s, m, m, m, rad;
//! inertial frame, z down). Rows may also be separated by `;` (so a table fits on one line,
//! e.g. in an XML attribute). Blank rows and lines starting with `#` are ignored; a first row
//! that has no number in it is taken as a header. Times must be strictly increasing. Errors
//! name the line, and the row within it when a line holds several.

use nalgebra::Vector3;
use serde::{Deserialize, Serialize};

/// One row of the table.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Waypoint {
    /// Time, s.
    pub t: f64,
    /// Position, m.
    pub x: Vector3<f64>,
    /// Yaw ψ, rad.
    pub yaw: f64,
}

/// A non-empty table of waypoints with strictly increasing times.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Waypoints(Vec<Waypoint>);

/// A table that could not be read, naming the line (1-based) where it went wrong.
#[derive(Clone, Debug, PartialEq)]
pub struct WaypointError {
    /// 1-based line number; 0 when the error concerns the whole table.
    pub line: usize,
    /// What is wrong.
    pub message: String,
}

impl std::fmt::Display for WaypointError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        if self.line == 0 {
            write!(f, "waypoints: {}", self.message)
        } else {
            write!(f, "waypoints line {}: {}", self.line, self.message)
        }
    }
}

impl std::error::Error for WaypointError {}

/// The flight path of thesis Table 5.1, with z = -5 at t = 25 s (the printed +5 is a typo:
/// the vehicle climbs steadily and z points down).
pub const TABLE_5_1_CSV: &str = "\
# t, x, y, z, psi (thesis Table 5.1; z down)
0, 0, 0, 0, 0
5, 1, 1, -1, 0
10, 1, 0, -2, 0
15, 0, 0, -3, 0
20, -1, -1, -4, 0
25, -1, -1, -5, 0
30, 0, 0, -6, 0
";

/// The same table on one line, rows separated by `;`.
pub const TABLE_5_1_ROWS: &str =
    "0,0,0,0,0; 5,1,1,-1,0; 10,1,0,-2,0; 15,0,0,-3,0; 20,-1,-1,-4,0; 25,-1,-1,-5,0; 30,0,0,-6,0";

impl Waypoints {
    /// Checks and wraps a list of waypoints.
    pub fn new(points: Vec<Waypoint>) -> Result<Self, WaypointError> {
        if points.is_empty() {
            return Err(WaypointError { line: 0, message: "the table has no waypoint".into() });
        }
        for (i, pair) in points.windows(2).enumerate() {
            if pair[1].t <= pair[0].t {
                return Err(WaypointError {
                    line: 0,
                    message: format!(
                        "waypoint {} (t = {}) is not after the one before it (t = {})",
                        i + 2,
                        pair[1].t,
                        pair[0].t
                    ),
                });
            }
        }
        let finite = |w: &Waypoint| w.t.is_finite() && w.yaw.is_finite() && w.x.iter().all(|c| c.is_finite());
        if let Some(i) = points.iter().position(|w| !finite(w)) {
            return Err(WaypointError { line: 0, message: format!("waypoint {} is not finite", i + 1) });
        }
        Ok(Waypoints(points))
    }

    /// Parses the CSV text form described in the module documentation.
    pub fn parse_csv(text: &str) -> Result<Self, WaypointError> {
        let mut points = Vec::new();
        let mut last: Option<(usize, f64)> = None;
        let mut seen_row = false;
        for (index, raw) in text.lines().enumerate() {
            let line = index + 1;
            if raw.trim().starts_with('#') {
                continue;
            }
            let rows: Vec<&str> = raw.split(';').collect();
            for (r, row) in rows.iter().enumerate() {
                let content = row.trim();
                if content.is_empty() {
                    continue;
                }
                let at = |message: String| {
                    let message = if rows.len() > 1 { format!("row {}: {message}", r + 1) } else { message };
                    WaypointError { line, message }
                };
                let fields: Vec<&str> = content.split(',').map(str::trim).collect();
                let numbers: Result<Vec<f64>, _> = fields.iter().map(|f| f.parse::<f64>()).collect();
                let numbers = match numbers {
                    Ok(n) => n,
                    // A header such as "t, x, y, z, psi": no field is a number.
                    Err(_) if !seen_row && fields.iter().all(|f| f.parse::<f64>().is_err()) => {
                        seen_row = true;
                        continue;
                    }
                    Err(_) => {
                        let bad = fields.iter().find(|f| f.parse::<f64>().is_err()).copied().unwrap_or("");
                        return Err(at(format!("'{bad}' is not a number")));
                    }
                };
                seen_row = true;
                if numbers.len() != 5 {
                    return Err(at(format!("expected 5 values (t, x, y, z, psi), found {}", numbers.len())));
                }
                if numbers.iter().any(|v| !v.is_finite()) {
                    return Err(at("values must be finite".into()));
                }
                let t = numbers[0];
                if let Some((prev_line, prev_t)) = last {
                    if t <= prev_t {
                        return Err(at(format!("t = {t} is not after t = {prev_t} on line {prev_line}")));
                    }
                }
                last = Some((line, t));
                points.push(Waypoint { t, x: Vector3::new(numbers[1], numbers[2], numbers[3]), yaw: numbers[4] });
            }
        }
        Waypoints::new(points)
    }

    /// The thesis' flight path (Table 5.1, corrected).
    pub fn table_5_1() -> Self {
        // The constant text is valid; a failure here would be a defect caught by the tests.
        Waypoints::parse_csv(TABLE_5_1_CSV)
            .unwrap_or_else(|_| Waypoints(vec![Waypoint { t: 0.0, x: Vector3::zeros(), yaw: 0.0 }]))
    }

    /// The rows, in time order.
    pub fn points(&self) -> &[Waypoint] {
        &self.0
    }

    /// Knot times.
    pub fn times(&self) -> Vec<f64> {
        self.0.iter().map(|w| w.t).collect()
    }

    /// Channel `c` of every row: 0, 1, 2 = x, y, z; 3 = yaw.
    pub fn channel(&self, c: usize) -> Vec<f64> {
        self.0.iter().map(|w| if c < 3 { w.x[c] } else { w.yaw }).collect()
    }
}

/// Index of the last knot at or before `t` (0 if `t` is before the first knot).
pub(crate) fn segment_index(times: &[f64], t: f64) -> usize {
    times.iter().rposition(|&k| k <= t).unwrap_or_default()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn table_5_1_climbs_to_minus_six() {
        let w = Waypoints::table_5_1();
        assert_eq!(w.points().len(), 7);
        assert_eq!(w.channel(2), vec![0.0, -1.0, -2.0, -3.0, -4.0, -5.0, -6.0]);
        assert_eq!(w.times(), vec![0.0, 5.0, 10.0, 15.0, 20.0, 25.0, 30.0]);
    }

    #[test]
    fn header_comments_and_blank_lines_are_skipped() {
        let w = Waypoints::parse_csv("t,x,y,z,psi\n\n# comment\n0,1,2,3,0.5\n 2 , 0 , 0 , -1 , 0 \n").unwrap();
        assert_eq!(w.points().len(), 2);
        assert_eq!(w.points()[0].x, Vector3::new(1.0, 2.0, 3.0));
        assert_eq!(w.points()[0].yaw, 0.5);
    }

    #[test]
    fn errors_name_the_line() {
        let e = Waypoints::parse_csv("0,0,0,0,0\n1,0,0,0\n").unwrap_err();
        assert_eq!(e.line, 2);
        assert!(e.message.contains("found 4"));
        let e = Waypoints::parse_csv("# c\n0,0,0,0,0\n\n1,0,x,0,0\n").unwrap_err();
        assert_eq!(e.line, 4);
        assert!(e.to_string().starts_with("waypoints line 4"));
        let e = Waypoints::parse_csv("0,0,0,0,0\n1,0,0,0,0\n1,0,0,0,0\n").unwrap_err();
        assert_eq!(e.line, 3);
        let e = Waypoints::parse_csv("0,0,0,0,0\n2,0,0,inf,0\n").unwrap_err();
        assert_eq!(e.line, 2);
        // A mistyped first row is an error, not a header.
        assert_eq!(Waypoints::parse_csv("0,0,x,0,0\n").unwrap_err().line, 1);
        assert_eq!(Waypoints::parse_csv("# nothing\n").unwrap_err().line, 0);
    }

    #[test]
    fn rows_may_share_a_line() {
        assert_eq!(Waypoints::parse_csv(TABLE_5_1_ROWS).unwrap(), Waypoints::table_5_1());
        let e = Waypoints::parse_csv("0,0,0,0,0; 1,0,0,0,0\n2,0,0,0,0; 3,0,0;").unwrap_err();
        assert_eq!(e.line, 2);
        assert!(e.message.starts_with("row 2: expected 5 values"), "{e}");
    }

    #[test]
    fn segment_lookup() {
        let t = [0.0, 1.0, 3.0];
        assert_eq!(segment_index(&t, -1.0), 0);
        assert_eq!(segment_index(&t, 0.0), 0);
        assert_eq!(segment_index(&t, 1.0), 1);
        assert_eq!(segment_index(&t, 2.9), 1);
        assert_eq!(segment_index(&t, 5.0), 2);
    }
}
