//! CSV sources as people write them: a BOM from a spreadsheet, quoted names, a column twice.

use std::path::Path;

use quadfmi_fmi_import::ErrorKind;
use quadfmi_fmi_import::Slave;
use quadfmi_master::signal::{CsvSignal, Interpolation};

fn parse(text: &str) -> quadfmi_fmi_import::Result<CsvSignal> {
    CsvSignal::parse("wind", Path::new("wind.csv"), text, Some("time"), Interpolation::Linear)
}

fn column_names(s: &CsvSignal) -> Vec<&str> {
    s.description().variables.iter().map(|v| v.name.as_str()).collect()
}

#[test]
fn two_columns_of_one_name_are_an_error_naming_file_and_line() {
    let e = parse("# gusts\ntime,speed,dir,speed\n0,1,2,3\n").expect_err("duplicate");
    assert_eq!(e.kind(), ErrorKind::Signal);
    let text = e.to_string();
    assert!(text.contains("wind.csv:2"), "{text}");
    assert!(text.contains("'speed'"), "{text}");
}

#[test]
fn a_byte_order_mark_before_the_header_is_skipped() {
    let s = parse("\u{feff}time,speed\n0,1\n1,3\n").expect("BOM");
    assert_eq!(column_names(&s), ["speed"]);
    assert_eq!(s.value(0, 0.5), 2.0);
}

#[test]
fn a_quoted_header_keeps_its_commas_and_quotes() {
    let s = parse("time,\"speed, m/s\",\"say \"\"hi\"\"\"\n0,1,2\n").expect("quoted");
    assert_eq!(column_names(&s), ["speed, m/s", "say \"hi\""]);
    let s = parse("\"time\",\"a\"\n0,1\n").expect("quoted time");
    assert_eq!(column_names(&s), ["a"]);
}

#[test]
fn an_unterminated_quote_is_an_error_naming_the_line() {
    let e = parse("time,\"speed\n0,1\n").expect_err("open quote");
    assert!(e.to_string().contains("wind.csv:1"), "{e}");
}
