//! libFuzzer entry point for rovray_fuzz::lex.
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| rovray_fuzz::lex(data));
