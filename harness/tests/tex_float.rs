//! Texture sampling bit for bit: `c-examples/tex_wrap_filters.c` (every wrap
//! mode × filter × texture environment, the other formats, a
//! non-power-of-two texture, LOD bias, 1D, 3D and cube maps) must render exactly what
//! Mesa's llvmpipe renders, pixel for pixel, where the compare suite only
//! asks for ±1. It pins llvmpipe's float filtering path for GL_CLAMP,
//! GL_CLAMP_TO_BORDER and GL_MIRRORED_REPEAT (`src/texture/sample_float.rs`),
//! its NEAREST-inside-linear rule when the two filters differ, the 8-bit
//! path's truncated mipmap weight, the LOD bias rounded to 1/256 and the
//! cube maps' CLAMP_TO_EDGE (`src/texture/sample.rs`).
//!
//! Expected: live Mesa where the system libOSMesa is installed (it must also
//! still equal the committed `tests/reference/tex_wrap_filters.png`), the
//! committed reference elsewhere (SOFTGL_REQUIRE_LIVE=1 forbids that).
//!
//! Run: `cargo test -p softgl-harness --release --test tex_float`

use image::RgbaImage;
use softgl_harness::compare::{read_pam, read_png, run_with_timeout};
use softgl_harness::{
    build_softgl, command, compile_c, out_dir, root, system_osmesa_available, LinkWith, RunOn,
};
use std::path::Path;
use std::time::Duration;

const SCENE: &str = "tex_wrap_filters";
/// The scene's cells (its header comment): 24×24 pixels, 21 to a row.
const CELL: u32 = 24;

/// The cell a pixel belongs to, for the failure message.
fn cell_name(x: u32, y: u32, width: u32) -> String {
    let c = (y / CELL) * (width / CELL) + x / CELL;
    let wraps = [
        "REPEAT",
        "CLAMP",
        "CLAMP_TO_EDGE",
        "CLAMP_TO_BORDER",
        "MIRRORED_REPEAT",
        "s REPEAT/t CLAMP",
        "s MIRRORED/t EDGE",
    ];
    let filters = ["N/N", "L/L", "NMN/L", "LMN/N", "NML/L", "LML/L"];
    let envs = ["MODULATE", "DECAL", "BLEND", "ADD", "REPLACE", "COMBINE"];
    let c = c as usize;
    if c < 252 {
        return format!(
            "cell {c}: {} {} {}",
            wraps[c / 36],
            filters[c / 6 % 6],
            envs[c % 6]
        );
    }
    let k = c - 252;
    let what = match k {
        0..=34 => format!("format {} {}", k / 7, wraps[k % 7]),
        35..=48 => format!("6x5 {}", wraps[(k - 35) / 2]),
        49..=55 => format!("LOD bias {}", wraps[k - 49]),
        56..=69 => format!("1D {}", wraps[(k - 56) / 2]),
        70..=83 => format!("3D {}", wraps[(k - 70) / 2]),
        84..=97 => format!("cube map {}", wraps[(k - 84) / 2]),
        _ => format!("LINEAR/NEAREST no mipmaps {}", wraps[(k - 98).min(6)]),
    };
    format!("cell {c}: {what}")
}

/// Every pixel where `a` and `b` differ.
fn differences(a: &RgbaImage, b: &RgbaImage) -> Vec<String> {
    assert_eq!(a.dimensions(), b.dimensions(), "image sizes differ");
    let mut v = Vec::new();
    for (x, y, pa) in a.enumerate_pixels() {
        let pb = b.get_pixel(x, y);
        if pa != pb {
            v.push(format!(
                "({x}, {y}) {}: expected {:?}, softgl {:?}",
                cell_name(x, y, a.width()),
                pa.0,
                pb.0
            ));
        }
    }
    v
}

fn render(exe: &Path, on: RunOn, lib: &Path, out: &Path) -> RgbaImage {
    let pam = out.join(format!("{SCENE}.{on:?}.pam"));
    let _ = std::fs::remove_file(&pam);
    let mut cmd = command(exe, on, lib);
    cmd.arg(&pam);
    run_with_timeout(cmd, &pam.with_extension("log"), Duration::from_secs(60))
        .unwrap_or_else(|e| panic!("{SCENE} on {on:?}: {e}"));
    read_pam(&pam).unwrap()
}

#[test]
fn tex_wrap_filters_is_bit_identical_to_llvmpipe() {
    let live = system_osmesa_available();
    let require_live =
        std::env::var("SOFTGL_REQUIRE_LIVE").is_ok_and(|v| !v.is_empty() && v != "0");
    assert!(
        live || !require_live,
        "SOFTGL_REQUIRE_LIVE is set but the system libOSMesa is not available"
    );
    let lib = build_softgl();
    let out = out_dir("tex_float");
    let src = root().join("c-examples").join(format!("{SCENE}.c"));
    let exe = out.join(SCENE);
    let inc = [root().join("c-examples")];
    let link = if live {
        LinkWith::SystemOsmesa
    } else {
        LinkWith::Softgl
    };
    compile_c(&src, &exe, link, &lib, &inc);
    let reference = read_png(&root().join(format!("tests/reference/{SCENE}.png"))).unwrap();
    let expected = if live {
        let mesa = render(&exe, RunOn::Mesa, &lib, &out);
        let stale = differences(&reference, &mesa);
        assert!(
            stale.is_empty(),
            "live Mesa differs from tests/reference/{SCENE}.png at {} pixels, e.g. {}",
            stale.len(),
            stale[0]
        );
        mesa
    } else {
        reference
    };
    let actual = render(&exe, RunOn::Softgl, &lib, &out);
    let diffs = differences(&expected, &actual);
    assert!(
        diffs.is_empty(),
        "{} pixels differ from Mesa:\n{}",
        diffs.len(),
        diffs
            .iter()
            .take(40)
            .cloned()
            .collect::<Vec<_>>()
            .join("\n")
    );
}
