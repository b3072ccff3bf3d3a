//! Recorded rows as the viewer's page, for `Result.view()` and `Result._repr_html_()`.

use numpy::PyReadonlyArray2;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;

use quadfmi_experiment::report_page::plant_vehicles;
use quadfmi_viewer::{flight_page, Table};

/// The page of `rows` (time first, then one column per name of `columns`), and what its
/// messages say (no rows, one row, no position, values that are not finite).
#[pyfunction]
pub fn view_html(
    title: &str,
    columns: Vec<String>,
    rows: PyReadonlyArray2<'_, f64>,
) -> PyResult<(String, Vec<String>)> {
    let array = rows.as_array();
    if array.ncols() != columns.len() + 1 {
        return Err(PyValueError::new_err(format!(
            "the rows have {} columns, not the time and the {} named",
            array.ncols(),
            columns.len()
        )));
    }
    let names: Vec<String> = std::iter::once("time".to_string()).chain(columns).collect();
    let values = (0..array.ncols()).map(|c| array.column(c).to_vec()).collect();
    let table = Table { names, columns: values, lines: vec![0; array.nrows()] };
    let vehicles = plant_vehicles(&table);
    Ok(flight_page(title, table, vehicles).html())
}
