//! The image does not depend on the number of render threads.

use pov_tests::render_file;
use std::path::PathBuf;

#[test]
fn one_and_three_threads_give_identical_images() {
    let scene = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("scenes/aa_method2.pov");
    let args = vec!["+AM2".to_string(), "+A0.2".to_string()];
    let render = |threads| {
        let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().unwrap();
        pool.install(|| render_file(&scene, 97, 71, &args).unwrap())
    };
    assert_eq!(render(1).into_raw(), render(3).into_raw());
}
