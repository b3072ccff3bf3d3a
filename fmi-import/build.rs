//! Compiles the C shim that turns the variadic FMI 2.0 logger callback into a plain call.
fn main() {
    println!("cargo:rerun-if-changed=src/fmi2_logger.c");
    cc::Build::new().file("src/fmi2_logger.c").warnings(true).compile("quadfmi_fmi2_logger");
}
