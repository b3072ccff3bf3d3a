//! The front end, built into the binary: the vendored libraries with their licences
//! (assets/vendor/README.md) and the page's own scripts and style, one file per idea.

/// three.js with OrbitControls, defining the global `THREE`.
pub const THREE: &str = include_str!("../assets/vendor/three-0.188.0.min.js");
/// three.js' licence.
pub const THREE_LICENSE: &str = include_str!("../assets/vendor/three-LICENSE");
/// uPlot, defining the global `uPlot`.
pub const UPLOT: &str = include_str!("../assets/vendor/uPlot-1.6.32.iife.min.js");
/// uPlot's style.
pub const UPLOT_CSS: &str = include_str!("../assets/vendor/uPlot-1.6.32.min.css");
/// uPlot's licence.
pub const UPLOT_LICENSE: &str = include_str!("../assets/vendor/uPlot-LICENSE");

/// The page's layout and colours.
pub const PAGE_CSS: &str = include_str!("../assets/page.css");
/// Decoding the data and the series of a flight.
pub const DATA_JS: &str = include_str!("../assets/data.js");
/// The 3D replay.
pub const REPLAY_JS: &str = include_str!("../assets/replay.js");
/// The plots beside the replay, and the summary charts.
pub const PLOTS_JS: &str = include_str!("../assets/plots.js");
/// The page: messages, the flight picker, the controls that tie replay and plots together.
pub const PAGE_JS: &str = include_str!("../assets/page.js");

/// Versions of the vendored libraries, as the page's licence section names them.
pub const LIBRARIES: [(&str, &str, &str); 2] =
    [("three.js", "0.188.0", THREE_LICENSE), ("uPlot", "1.6.32", UPLOT_LICENSE)];
