//! Compiles the C shim that turns the variadic FMI 2.0 logger callback into a plain call.
fn main() {
    println!("cargo:rerun-if-changed=src/import/fmi2_logger.c");
    cc::Build::new().file("src/import/fmi2_logger.c").warnings(true).compile("orchestrator_fmi2_logger");
}
