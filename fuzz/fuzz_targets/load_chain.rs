//! Any chain file: loading gives a chain or an error with a line, never panics; a loaded
//! chain evaluates and samples a short grid without panicking.
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else { return };
    if let Ok(chain) = chainlab::model::load(text) {
        let t0 = chain.grid().time(0);
        let _ = chain.evaluate(t0);
        if let Ok(grid) = chainlab::kinematics::TimeGrid::new(t0, 0.5, t0 + 2.0) {
            let _ = chain.sample(&grid);
        }
    }
});
