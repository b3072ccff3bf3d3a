//! Compiles the variadic FMI 2.0 logger, which stable Rust cannot define.
fn main() {
    println!("cargo:rerun-if-changed=fmi2_callbacks.c");
    cc::Build::new().file("fmi2_callbacks.c").compile("fuzz_fmi2_callbacks");
}
