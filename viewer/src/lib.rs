//! Recorded flights as one self-contained HTML page: a 3D replay of every vehicle (body, arms,
//! rotors coloured by thrust, trail, desired path, thrust vector) beside plots linked to the
//! replay's time. The page holds its data, three.js and uPlot inline, so it opens from disk
//! with no server and no network.
//!
//! The viewer knows nothing of FMI: it takes recorded series as the master's CSV has them (a
//! time column, then `instance.variable` columns, vector elements as `x[1]`, matrices as
//! `R[1,2]`) and finds vehicles by their column names: an instance with `x[1]`, `x[2]`, `x[3]`
//! is a vehicle, its attitude from `q`, `R` or `rpy`, its rotors from `rotor_thrust` and
//! `rotor_speed`. What the columns cannot tell (rotor layout, arm length, rotor limits, which
//! instance's `xd` is a vehicle's desired position) comes as [`VehicleInfo`].

mod assets;
mod encode;
mod page;
mod table;
mod vehicles;

pub use page::{flight_messages, flight_page, Chart, ChartKind, Flight, Page};
pub use table::{read_csv, Table, TableError};
pub use vehicles::{find_vehicles, Layout, VehicleColumns, VehicleInfo};
