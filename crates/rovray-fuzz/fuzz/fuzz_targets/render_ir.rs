//! libFuzzer entry point for rovray_fuzz::render_ir.
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| rovray_fuzz::render_ir(data));
