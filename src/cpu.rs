//! Run-time CPU feature detection for the `#[target_feature(enable =
//! "fma,sse4.1,avx2")]` variants of the geometry front end (transform,
//! lighting, the window pass) and the rasterizer (the tile loop, the fill
//! kernel's AVX2 forms). Those variants compute exactly what the
//! portable code computes — `mul_add` is fused either way (a libm call
//! without the feature) and Rust never contracts `a * b + c` — they are
//! only faster.

use std::sync::atomic::{AtomicU8, Ordering};

/// 0: not checked yet, 1: no, 2: yes.
static FMA: AtomicU8 = AtomicU8::new(0);

/// Whether the CPU has FMA, SSE4.1 and AVX2 (checked once).
#[inline]
pub(crate) fn has_fma() -> bool {
    match FMA.load(Ordering::Relaxed) {
        0 => {
            let yes = detect();
            FMA.store(if yes { 2 } else { 1 }, Ordering::Relaxed);
            yes
        }
        v => v == 2,
    }
}

fn detect() -> bool {
    #[cfg(target_arch = "x86_64")]
    {
        std::arch::is_x86_feature_detected!("fma")
            && std::arch::is_x86_feature_detected!("sse4.1")
            && std::arch::is_x86_feature_detected!("avx2")
    }
    #[cfg(not(target_arch = "x86_64"))]
    {
        false
    }
}
