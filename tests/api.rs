//! The Rust API does what GL 1.5 says, checked against hand-computed
//! values: coverage, glReadPixels conversions and pack parameters, clear
//! colour conversion, matrix queries, glGet conversions, stack depths, the
//! provoking vertex of flat shading, face culling.

mod common;

use common::{ctx, px, window_coords};
use softgl::gl::*;
use softgl::*;

const WHITE: [u8; 4] = [255; 4];
const NONE: [u8; 4] = [0; 4];

/// The set of GL window pixels (x, y) that are not `bg`.
fn covered(gl: &mut Context, bg: [u8; 4]) -> Vec<(u32, u32)> {
    let img = gl.read_image();
    let mut v = Vec::new();
    for y in 0..img.height() {
        for x in 0..img.width() {
            if px(&img, x, y) != bg {
                v.push((x, y));
            }
        }
    }
    v
}

fn expected(w: u32, h: u32, inside: impl Fn(u32, u32) -> bool) -> Vec<(u32, u32)> {
    let mut v = Vec::new();
    for y in 0..h {
        for x in 0..w {
            if inside(x, y) {
                v.push((x, y));
            }
        }
    }
    v
}

fn tri(gl: &mut Context, v: [[f32; 2]; 3]) {
    gl.begin(Primitive::Triangles).unwrap();
    for p in v {
        gl.vertex(p[0], p[1], 0.0, 1.0);
    }
    gl.end().unwrap();
}

// ---------------------------------------------------------------- coverage

#[test]
fn triangle_covers_the_pixels_whose_centres_it_contains() {
    // GL 1.5 §3.5.1: a fragment is produced for each pixel centre (x+½, y+½)
    // inside the triangle; centres exactly on an edge go to one side only
    // (softgl, like llvmpipe: left and bottom edges in, right and top out).
    // Legs on x = 2.5 and y = 2.5 (through centres: in), hypotenuse
    // x + y = 13 (through centres; interior on its -x side: out).
    for winding in [[0, 1, 2], [0, 2, 1]] {
        let mut gl = ctx(32, 32);
        window_coords(&mut gl);
        gl.clear(GL_COLOR_BUFFER_BIT).unwrap();
        let v = [[2.5, 2.5], [10.5, 2.5], [2.5, 10.5]];
        tri(&mut gl, winding.map(|i| v[i]));
        let want = expected(32, 32, |x, y| x >= 2 && y >= 2 && x + y <= 11);
        assert_eq!(want.len(), 36); // 8 + 7 + … + 1
        assert_eq!(covered(&mut gl, NONE), want, "winding {winding:?}");
    }
}

#[test]
fn rectangles_cover_by_pixel_centres() {
    // FINDINGS §1.1: [2,6]² and [2.49,6.49]² cover x,y ∈ 2..=5; [2.51,6.51]²
    // covers 3..=6; [2.5,6.5]² (edges on centres) covers 2..=5.
    for (lo, hi, first) in [
        (2.0f32, 6.0f32, 2u32),
        (2.49, 6.49, 2),
        (2.51, 6.51, 3),
        (2.5, 6.5, 2),
    ] {
        let mut gl = ctx(16, 16);
        window_coords(&mut gl);
        gl.clear(GL_COLOR_BUFFER_BIT).unwrap();
        gl.rect(lo, lo, hi, hi).unwrap();
        let want = expected(16, 16, |x, y| {
            (first..first + 4).contains(&x) && (first..first + 4).contains(&y)
        });
        assert_eq!(covered(&mut gl, NONE), want, "rect [{lo}, {hi}]²");
    }
}

#[test]
fn viewport_maps_ndc_to_window() {
    // GL 1.5 §2.11.1: x_w = (p_x / 2) x_d + o_x. Identity matrices, viewport
    // (4, 2, 8, 6): NDC [-1,1]² covers x 4..=11, y 2..=7.
    let mut gl = ctx(20, 12);
    gl.clear(GL_COLOR_BUFFER_BIT).unwrap();
    gl.viewport(4, 2, 8, 6).unwrap();
    gl.rect(-1.0, -1.0, 1.0, 1.0).unwrap();
    let want = expected(20, 12, |x, y| (4..12).contains(&x) && (2..8).contains(&y));
    assert_eq!(covered(&mut gl, NONE), want);
    assert_eq!(px(&gl.read_image(), 4, 2), WHITE, "default colour is white");
}

// ---------------------------------------------------------------- glReadPixels

const A: [u8; 4] = [10, 20, 30, 40];
const B: [u8; 4] = [200, 100, 50, 250];

fn c8(k: u8) -> f32 {
    k as f32 / 255.0
}

/// A 4×2 context whose pixel (0,0) is A and every other pixel B; depth
/// row 0 = 0.25, 0.5, 1.0, 0.0 (row 1: 1.0); stencil 0x5A.
fn readback_ctx() -> Context {
    let mut gl = ctx(4, 2);
    gl.clear_color(c8(B[0]), c8(B[1]), c8(B[2]), c8(B[3]));
    gl.clear_stencil(0x5A).unwrap();
    gl.clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT)
        .unwrap();
    gl.enable(Cap::ScissorTest).unwrap();
    gl.scissor(0, 0, 1, 1).unwrap();
    gl.clear_color(c8(A[0]), c8(A[1]), c8(A[2]), c8(A[3]));
    gl.clear(GL_COLOR_BUFFER_BIT).unwrap();
    for (x, d) in [(0, 0.25), (1, 0.5), (2, 1.0), (3, 0.0)] {
        gl.scissor(x, 0, 1, 1).unwrap();
        gl.clear_depth(d).unwrap();
        gl.clear(GL_DEPTH_BUFFER_BIT).unwrap();
    }
    gl.disable(Cap::ScissorTest).unwrap();
    gl
}

fn read(gl: &mut Context, x: i32, w: i32, f: PixelFormat, t: PixelType) -> Vec<u8> {
    let n = gl.read_pixels_size(w, 1, f, t);
    let mut out = vec![0xEE; n];
    gl.read_pixels(x, 0, w, 1, f, t, &mut out).unwrap();
    out
}

fn floats(b: &[u8]) -> Vec<f32> {
    b.chunks_exact(4)
        .map(|c| f32::from_ne_bytes(c.try_into().unwrap()))
        .collect()
}

fn u16s(b: &[u8]) -> Vec<u16> {
    b.chunks_exact(2)
        .map(|c| u16::from_ne_bytes(c.try_into().unwrap()))
        .collect()
}

fn u32s(b: &[u8]) -> Vec<u32> {
    b.chunks_exact(4)
        .map(|c| u32::from_ne_bytes(c.try_into().unwrap()))
        .collect()
}

#[test]
fn read_pixels_colour_formats_unsigned_byte() {
    use PixelFormat as F;
    let mut gl = readback_ctx();
    let ub = PixelType::UnsignedByte;
    let r = |gl: &mut Context, f| read(gl, 0, 2, f, ub);
    assert_eq!(r(&mut gl, F::Rgba), [A, B].concat());
    assert_eq!(r(&mut gl, F::Rgb)[..6], [10, 20, 30, 200, 100, 50]);
    assert_eq!(r(&mut gl, F::Bgra), [30, 20, 10, 40, 50, 100, 200, 250]);
    assert_eq!(r(&mut gl, F::Bgr)[..6], [30, 20, 10, 50, 100, 200]);
    // GL 1.5 §4.3.2: L = R + G + B, clamped to [0,1]: 60 and 350 → 255.
    assert_eq!(r(&mut gl, F::Luminance)[..2], [60, 255]);
    assert_eq!(r(&mut gl, F::LuminanceAlpha), [60, 40, 255, 250]);
    assert_eq!(r(&mut gl, F::Alpha)[..2], [40, 250]);
    assert_eq!(r(&mut gl, F::Red)[..2], [10, 200]);
    assert_eq!(r(&mut gl, F::Green)[..2], [20, 100]);
    assert_eq!(r(&mut gl, F::Blue)[..2], [30, 50]);
}

#[test]
fn read_pixels_colour_formats_float() {
    use PixelFormat as F;
    let mut gl = readback_ctx();
    let fl = PixelType::Float;
    // Table 2.9's k / 255, computed as Mesa does: k · (1/255) in f32,
    // which differs from the quotient for 30, 50, 100, 200, 250
    // (harness/c-tests/probes/pixel_pack.c J).
    let want = |c: &[u8]| {
        c.iter()
            .map(|&k| k as f32 * (1.0 / 255.0))
            .collect::<Vec<_>>()
    };
    assert_ne!(want(&[30])[0], 30.0 / 255.0);
    assert_eq!(
        floats(&read(&mut gl, 0, 2, F::Rgba, fl)),
        [want(&A), want(&B)].concat()
    );
    assert_eq!(
        floats(&read(&mut gl, 0, 2, F::Rgb, fl)),
        [want(&A[..3]), want(&B[..3])].concat()
    );
    assert_eq!(
        floats(&read(&mut gl, 0, 2, F::Bgra, fl)),
        want(&[30, 20, 10, 40, 50, 100, 200, 250])
    );
    assert_eq!(floats(&read(&mut gl, 0, 2, F::Alpha, fl)), want(&[40, 250]));
    // L = R + G + B summed in f32 (Mesa: 0x1.e1e1e4p-3, pixel_pack.c E).
    let l = floats(&read(&mut gl, 0, 2, F::Luminance, fl));
    assert_eq!(l[0], f32::from_bits(0x3e70_f0f2), "L = {}", l[0]);
    assert_eq!(l[1], 1.0, "L is clamped to 1");
}

#[test]
fn read_pixels_colour_formats_unsigned_short() {
    use PixelFormat as F;
    let mut gl = readback_ctx();
    let us = PixelType::UnsignedShort;
    // k / 255 × 65535 = 257 k exactly.
    let want = |c: &[u8]| c.iter().map(|&k| k as u16 * 257).collect::<Vec<_>>();
    assert_eq!(
        u16s(&read(&mut gl, 0, 2, F::Rgba, us)),
        [want(&A), want(&B)].concat()
    );
    assert_eq!(
        u16s(&read(&mut gl, 0, 2, F::Rgb, us)),
        [want(&A[..3]), want(&B[..3])].concat()
    );
    assert_eq!(
        u16s(&read(&mut gl, 0, 2, F::Bgra, us)),
        want(&[30, 20, 10, 40, 50, 100, 200, 250])
    );
    assert_eq!(
        u16s(&read(&mut gl, 0, 2, F::Luminance, us)),
        [60 * 257, 65535]
    );
    assert_eq!(u16s(&read(&mut gl, 0, 2, F::Alpha, us)), want(&[40, 250]));
}

#[test]
fn read_pixels_signed_and_wide_types_convert_like_mesa() {
    // Measured on Mesa 22.3.6 llvmpipe (harness/c-tests/probes/pixel_pack.c
    // J): an 8-bit component k reads back as BYTE (127k + 127)/255, SHORT
    // (32767k + 127)/255, INT 8421504k + k/2, UNSIGNED_INT 0x01010101k,
    // and 10-bit fields as 4k + k/64.
    use PixelFormat as F;
    let mut gl = readback_ctx();
    let ks: Vec<u32> = A.iter().chain(&B).map(|&k| k as u32).collect();
    let b = read(&mut gl, 0, 2, F::Rgba, PixelType::Byte);
    assert_eq!(
        b,
        ks.iter()
            .map(|k| ((127 * k + 127) / 255) as u8)
            .collect::<Vec<_>>()
    );
    let s = read(&mut gl, 0, 2, F::Rgba, PixelType::Short);
    let want: Vec<u16> = ks
        .iter()
        .map(|k| ((32767 * k + 127) / 255) as u16)
        .collect();
    assert_eq!(u16s(&s), want);
    let i = read(&mut gl, 0, 2, F::Rgba, PixelType::Int);
    assert_eq!(
        u32s(&i),
        ks.iter().map(|k| 8_421_504 * k + k / 2).collect::<Vec<_>>()
    );
    let u = read(&mut gl, 0, 2, F::Rgba, PixelType::UnsignedInt);
    assert_eq!(
        u32s(&u),
        ks.iter().map(|k| 0x0101_0101 * k).collect::<Vec<_>>()
    );
    let p = read(&mut gl, 0, 1, F::Rgba, PixelType::UnsignedInt1010102);
    let f = |k: u32| 4 * k + k / 64;
    // A: 40 in 2 bits is (3·40 + 127)/255 = 0.
    let want = (f(10) << 22) | (f(20) << 12) | (f(30) << 2);
    assert_eq!(u32s(&p), [want]);
}

#[test]
fn read_pixels_depth_and_stencil() {
    let mut gl = readback_ctx();
    let d = PixelFormat::DepthComponent;
    // z24 = rne(z × (2²⁴−1)): 0.25 → 0x400000, 0.5 → 0x800000 (FINDINGS §3.2).
    // UNSIGNED_INT = (2³²−1) × z24 / (2²⁴−1) = (z24 << 8) | (z24 >> 16).
    assert_eq!(
        u32s(&read(&mut gl, 0, 4, d, PixelType::UnsignedInt)),
        [0x4000_0040, 0x8000_0080, 0xFFFF_FFFF, 0]
    );
    // FLOAT = z24 / (2²⁴−1).
    assert_eq!(
        floats(&read(&mut gl, 0, 4, d, PixelType::Float)),
        [
            (0x40_0000 as f64 / 16_777_215.0) as f32,
            (0x80_0000 as f64 / 16_777_215.0) as f32,
            1.0,
            0.0
        ]
    );
    assert_eq!(
        u16s(&read(&mut gl, 0, 4, d, PixelType::UnsignedShort)),
        [0x4000, 0x8000, 0xFFFF, 0]
    );
    // UNSIGNED_BYTE truncates ⌊255 f⌋ as Mesa does (0.25 → 63, 0.5 → 127:
    // pixel_pack.c K, K2).
    assert_eq!(
        read(&mut gl, 0, 4, d, PixelType::UnsignedByte),
        [0x3F, 0x7F, 0xFF, 0]
    );
    // The raw buffer agrees (bottom row first).
    let raw = gl.depth_buffer();
    assert_eq!(&raw[..4], &[0x40_0000, 0x80_0000, 0xFF_FFFF, 0]);
    assert_eq!(
        &raw[4..],
        &[0xFF_FFFF; 4],
        "row 1 keeps the first clear (1.0)"
    );
    assert_eq!(
        read(
            &mut gl,
            0,
            4,
            PixelFormat::StencilIndex,
            PixelType::UnsignedByte
        ),
        [0x5A; 4]
    );
    // Table 4.5 masks BYTE indices with 2^7 − 1 (Mesa: 200 → 72, pixel_pack.c G2).
    gl.clear_stencil(200).unwrap();
    gl.clear(GL_STENCIL_BUFFER_BIT).unwrap();
    assert_eq!(
        read(&mut gl, 0, 2, PixelFormat::StencilIndex, PixelType::Byte),
        [72, 72]
    );
    // GL_PACK_SWAP_BYTES reverses the bytes of each element.
    gl.pixel_store(GL_PACK_SWAP_BYTES, 1.0).unwrap();
    let sw = read(&mut gl, 0, 2, d, PixelType::UnsignedShort);
    assert_eq!(u16s(&sw), [0x0040, 0x0080]);
    let sw = read(&mut gl, 0, 1, d, PixelType::UnsignedInt);
    assert_eq!(u32s(&sw), [0x4000_0040u32.swap_bytes()]);
}

#[test]
fn read_pixels_pack_alignment() {
    // GL 1.5 §4.3.2 / §3.6.4: rows start at multiples of GL_PACK_ALIGNMENT.
    // 3×2 RGB bytes: 9 bytes a row.
    let mut gl = readback_ctx();
    for (align, stride) in [(1usize, 9usize), (2, 10), (4, 12), (8, 16)] {
        gl.pixel_store(GL_PACK_ALIGNMENT, align as f64).unwrap();
        let n = gl.read_pixels_size(3, 2, PixelFormat::Rgb, PixelType::UnsignedByte);
        assert_eq!(n, stride + 9, "alignment {align}");
        let mut out = vec![0xEE; stride + 9 + 4];
        gl.read_pixels(
            0,
            0,
            3,
            2,
            PixelFormat::Rgb,
            PixelType::UnsignedByte,
            &mut out,
        )
        .unwrap();
        let row0 = [&A[..3], &B[..3], &B[..3]].concat();
        let row1 = [&B[..3], &B[..3], &B[..3]].concat();
        assert_eq!(&out[..9], &row0[..], "alignment {align}");
        assert!(out[9..stride].iter().all(|&b| b == 0xEE), "padding written");
        assert_eq!(&out[stride..stride + 9], &row1[..], "alignment {align}");
        assert!(
            out[stride + 9..].iter().all(|&b| b == 0xEE),
            "wrote past the end"
        );
    }
    // A 4-byte group is never padded: RGBA rows stay 4w bytes at alignment 8.
    assert_eq!(
        gl.read_pixels_size(3, 2, PixelFormat::Rgba, PixelType::UnsignedByte),
        12 + 16
    );
    assert_eq!(
        gl.read_pixels_size(3, 2, PixelFormat::Rgba, PixelType::Float),
        48 + 48
    );
}

#[test]
fn read_pixels_row_length_and_skips() {
    let mut gl = readback_ctx();
    gl.pixel_store(GL_PACK_ALIGNMENT, 1.0).unwrap();
    gl.pixel_store(GL_PACK_ROW_LENGTH, 5.0).unwrap();
    gl.pixel_store(GL_PACK_SKIP_PIXELS, 2.0).unwrap();
    gl.pixel_store(GL_PACK_SKIP_ROWS, 1.0).unwrap();
    // Rows of 5 pixels (15 bytes); the image starts 1 row + 2 pixels in.
    let (stride, off) = (15usize, 15usize + 6);
    let n = gl.read_pixels_size(2, 2, PixelFormat::Rgb, PixelType::UnsignedByte);
    assert_eq!(n, off + stride + 6);
    let mut out = vec![0xEE; n + 8];
    gl.read_pixels(
        0,
        0,
        2,
        2,
        PixelFormat::Rgb,
        PixelType::UnsignedByte,
        &mut out,
    )
    .unwrap();
    let mut want = vec![0xEE; n + 8];
    want[off..off + 6].copy_from_slice(&[&A[..3], &B[..3]].concat());
    want[off + stride..off + stride + 6].copy_from_slice(&[&B[..3], &B[..3]].concat());
    assert_eq!(out, want);
    // With alignment 4 the 15-byte rows become 16.
    gl.pixel_store(GL_PACK_ALIGNMENT, 4.0).unwrap();
    assert_eq!(
        gl.read_pixels_size(2, 2, PixelFormat::Rgb, PixelType::UnsignedByte),
        16 + 6 + 16 + 6
    );
}

#[test]
fn read_pixels_outside_the_window_leaves_the_destination() {
    // Documented by the Rust API: pixels outside the framebuffer are not written.
    let mut gl = readback_ctx();
    let out = read(&mut gl, -1, 3, PixelFormat::Rgba, PixelType::UnsignedByte);
    assert_eq!(out, [&[0xEE; 4][..], &A, &B].concat());
    let out = read(&mut gl, 3, 2, PixelFormat::Rgba, PixelType::UnsignedByte);
    assert_eq!(out, [&B[..], &[0xEE; 4]].concat());
}

// ---------------------------------------------------------------- clear colour conversion

#[test]
fn clear_colour_converts_with_round_to_nearest_even() {
    // unorm8 = rne(float(c × 255)) (FINDINGS §2.1, §9): 0.5 → 127.5 → 128,
    // 0.2 → 51, 1/3 → 85; out-of-range values are clamped first.
    let mut gl = ctx(2, 1);
    gl.clear_color(0.5, 0.2, 1.0 / 3.0, 0.0);
    gl.clear(GL_COLOR_BUFFER_BIT).unwrap();
    assert_eq!(px(&gl.read_image(), 0, 0), [128, 51, 85, 0]);
    gl.clear_color(-0.5, 1.5, 1.0, 1e-9);
    gl.clear(GL_COLOR_BUFFER_BIT).unwrap();
    assert_eq!(px(&gl.read_image(), 1, 0), [0, 255, 255, 0]);
    // Exact ties k + ½ in float go to the even neighbour.
    let mut ties = 0;
    for k in 0u8..255 {
        let c = (k as f32 + 0.5) / 255.0;
        if c * 255.0 != k as f32 + 0.5 {
            continue;
        }
        ties += 1;
        let even = if k % 2 == 0 { k } else { k + 1 };
        gl.clear_color(c, c, c, c);
        gl.clear(GL_COLOR_BUFFER_BIT).unwrap();
        assert_eq!(
            px(&gl.read_image(), 0, 0),
            [even; 4],
            "c = {c} (= {k}.5 / 255)"
        );
    }
    assert!(ties > 20, "only {ties} exact ties found");
}

// ---------------------------------------------------------------- matrices

fn approx(a: &[f32], b: &[f32]) -> bool {
    a.len() == b.len() && a.iter().zip(b).all(|(x, y)| (x - y).abs() <= 1e-6)
}

#[test]
fn matrix_queries_after_translate_rotate_scale() {
    let mut gl = ctx(4, 4);
    gl.translate(1.0, 2.0, 3.0).unwrap();
    assert_eq!(
        gl.get_floats(GL_MODELVIEW_MATRIX).unwrap(),
        [1., 0., 0., 0., 0., 1., 0., 0., 0., 0., 1., 0., 1., 2., 3., 1.]
    );
    assert_eq!(
        gl.get_floats(GL_TRANSPOSE_MODELVIEW_MATRIX).unwrap(),
        [1., 0., 0., 1., 0., 1., 0., 2., 0., 0., 1., 3., 0., 0., 0., 1.]
    );
    // Translation composes on the right: T(1,2,3) · S(2,3,4) · T(1,1,1).
    gl.scale(2.0, 3.0, 4.0).unwrap();
    gl.translate(1.0, 1.0, 1.0).unwrap();
    assert_eq!(
        gl.get_floats(GL_MODELVIEW_MATRIX).unwrap(),
        [2., 0., 0., 0., 0., 3., 0., 0., 0., 0., 4., 0., 3., 5., 7., 1.]
    );
    // GL 1.5 §2.11.2 rotation: 90° about z takes x to y.
    gl.load_identity().unwrap();
    gl.rotate(90.0, 0.0, 0.0, 1.0).unwrap();
    let m = gl.get_floats(GL_MODELVIEW_MATRIX).unwrap();
    assert!(
        approx(
            &m,
            &[0., 1., 0., 0., -1., 0., 0., 0., 0., 0., 1., 0., 0., 0., 0., 1.]
        ),
        "{m:?}"
    );
    // R · T(1,0,0): the translation column is R (1,0,0) = (0,1,0).
    gl.translate(1.0, 0.0, 0.0).unwrap();
    let m = gl.get_floats(GL_MODELVIEW_MATRIX).unwrap();
    assert!(approx(&m[12..], &[0., 1., 0., 1.]), "{m:?}");
    // The axis is normalised: 120° about (1,1,1) (length √3) cycles x→y→z→x.
    gl.load_identity().unwrap();
    gl.rotate(120.0, 5.0, 5.0, 5.0).unwrap();
    let m = gl.get_floats(GL_MODELVIEW_MATRIX).unwrap();
    assert!(
        approx(
            &m,
            &[0., 1., 0., 0., 0., 0., 1., 0., 1., 0., 0., 0., 0., 0., 0., 1.]
        ),
        "{m:?}"
    );
    // glGetDoublev gives the same values.
    let d = gl.get_doubles(GL_MODELVIEW_MATRIX).unwrap();
    assert_eq!(d, m.iter().map(|&x| x as f64).collect::<Vec<_>>());
}

#[test]
fn matrix_queries_after_frustum_and_ortho() {
    let mut gl = ctx(4, 4);
    gl.matrix_mode(MatrixMode::Projection).unwrap();
    assert_eq!(
        gl.get_integers(GL_MATRIX_MODE).unwrap(),
        vec![GL_PROJECTION as i32]
    );
    // GL 1.5 §2.11.2: frustum(l=0, r=2, b=-1, t=3, n=2, f=6):
    // 2n/(r-l) = 2, 2n/(t-b) = 1, A = (r+l)/(r-l) = 1, B = (t+b)/(t-b) = ½,
    // C = -(f+n)/(f-n) = -2, D = -2fn/(f-n) = -6.
    gl.frustum(0.0, 2.0, -1.0, 3.0, 2.0, 6.0).unwrap();
    assert_eq!(
        gl.get_floats(GL_PROJECTION_MATRIX).unwrap(),
        [2., 0., 0., 0., 0., 1., 0., 0., 1., 0.5, -2., -1., 0., 0., -6., 0.]
    );
    assert_eq!(
        gl.get_floats(GL_TRANSPOSE_PROJECTION_MATRIX).unwrap(),
        [2., 0., 1., 0., 0., 1., 0.5, 0., 0., 0., -2., -6., 0., 0., -1., 0.]
    );
    assert_eq!(
        gl.get_floats(GL_MODELVIEW_MATRIX).unwrap(),
        gl.get_floats(GL_TEXTURE_MATRIX).unwrap(),
        "the other stacks stay identity"
    );
    // ortho(-1, 3, 0, 2, -1, 7): 2/(r-l) = ½, 2/(t-b) = 1, -2/(f-n) = -¼,
    // t = (-(r+l)/(r-l), -(t+b)/(t-b), -(f+n)/(f-n)) = (-½, -1, -¾).
    gl.load_identity().unwrap();
    gl.ortho(-1.0, 3.0, 0.0, 2.0, -1.0, 7.0).unwrap();
    assert_eq!(
        gl.get_floats(GL_PROJECTION_MATRIX).unwrap(),
        [0.5, 0., 0., 0., 0., 1., 0., 0., 0., 0., -0.25, 0., -0.5, -1., -0.75, 1.]
    );
    // glMultMatrix multiplies on the right; glLoadTransposeMatrix transposes.
    let m: [f32; 16] = std::array::from_fn(|i| i as f32);
    gl.matrix_mode(MatrixMode::Texture).unwrap();
    gl.mult_matrix(&m).unwrap();
    assert_eq!(gl.get_floats(GL_TEXTURE_MATRIX).unwrap(), m);
    gl.load_transpose_matrix(&m).unwrap();
    let t: Vec<f32> = (0..16).map(|i| ((i % 4) * 4 + i / 4) as f32).collect();
    assert_eq!(gl.get_floats(GL_TEXTURE_MATRIX).unwrap(), t);
    assert_eq!(gl.matrix(MatrixMode::Texture).to_vec(), t);
}

#[test]
fn stack_depth_queries() {
    let mut gl = ctx(4, 4);
    let depths = |gl: &Context| {
        [
            GL_MODELVIEW_STACK_DEPTH,
            GL_PROJECTION_STACK_DEPTH,
            GL_TEXTURE_STACK_DEPTH,
        ]
        .map(|p| gl.get_integers(p).unwrap()[0])
    };
    assert_eq!(depths(&gl), [1, 1, 1]);
    for _ in 0..3 {
        gl.push_matrix().unwrap();
    }
    assert_eq!(depths(&gl), [4, 1, 1]);
    gl.matrix_mode(MatrixMode::Projection).unwrap();
    gl.push_matrix().unwrap();
    gl.matrix_mode(MatrixMode::Texture).unwrap();
    gl.push_matrix().unwrap();
    gl.push_matrix().unwrap();
    assert_eq!(depths(&gl), [4, 2, 3]);
    gl.matrix_mode(MatrixMode::Modelview).unwrap();
    gl.pop_matrix().unwrap();
    assert_eq!(depths(&gl), [3, 2, 3]);
    assert_eq!(gl.matrix_stack_depth(MatrixMode::Modelview), 3);
    assert_eq!(gl.matrix_stack_depth(MatrixMode::Texture), 3);
    // Push copies the top; pop restores the previous top.
    gl.translate(5.0, 0.0, 0.0).unwrap();
    gl.push_matrix().unwrap();
    assert_eq!(gl.matrix(MatrixMode::Modelview)[12], 5.0);
    gl.translate(1.0, 0.0, 0.0).unwrap();
    assert_eq!(gl.matrix(MatrixMode::Modelview)[12], 6.0);
    gl.pop_matrix().unwrap();
    assert_eq!(gl.matrix(MatrixMode::Modelview)[12], 5.0);
}

// ---------------------------------------------------------------- glGet conversions

#[test]
fn get_integer_maps_colours_linearly() {
    // GL 1.5 §6.1.2 and table 4.6: colours, normals, the depth range and the
    // depth clear value become c = ((2³²−1) f − 1) / 2.
    let mut gl = ctx(4, 4);
    gl.color(1.0, 0.5, 0.25, -1.0);
    let c = gl.get_integers(GL_CURRENT_COLOR).unwrap();
    assert_eq!(c, [i32::MAX, 1_073_741_823, 536_870_911, i32::MIN]);
    gl.normal(0.0, -1.0, 1.0);
    let n = gl.get_integers(GL_CURRENT_NORMAL).unwrap();
    // f = 0 gives −½ exactly, which rounds to 0 or −1.
    assert!(n[0] == 0 || n[0] == -1, "normal x = 0 → {}", n[0]);
    assert_eq!(&n[1..], &[i32::MIN, i32::MAX]);
    gl.depth_range(0.25, 1.0).unwrap();
    assert_eq!(
        gl.get_integers(GL_DEPTH_RANGE).unwrap(),
        [536_870_911, i32::MAX]
    );
    gl.clear_color(1.0, 1.0, 0.5, 1.0);
    assert_eq!(
        gl.get_integers(GL_COLOR_CLEAR_VALUE).unwrap(),
        [i32::MAX, i32::MAX, 1_073_741_823, i32::MAX]
    );
    gl.clear_depth(0.5).unwrap();
    assert_eq!(
        gl.get_integers(GL_DEPTH_CLEAR_VALUE).unwrap(),
        [1_073_741_823]
    );
    // Other floats round to the nearest integer.
    gl.tex_coord(2.4, -2.6, 7.0, 1.0);
    assert_eq!(
        gl.get_integers(GL_CURRENT_TEXTURE_COORDS).unwrap(),
        [2, -3, 7, 1]
    );
    // Float and double queries give the stored values unchanged.
    assert_eq!(
        gl.get_floats(GL_CURRENT_COLOR).unwrap(),
        [1.0, 0.5, 0.25, -1.0]
    );
    assert_eq!(gl.get_doubles(GL_DEPTH_RANGE).unwrap(), [0.25, 1.0]);
}

#[test]
fn get_converts_booleans_enums_and_integers() {
    let mut gl = ctx(10, 6);
    // Booleans → 1/0 as integers and floats.
    gl.depth_mask(false).unwrap();
    gl.enable(Cap::Blend).unwrap();
    assert_eq!(gl.get_integers(GL_DEPTH_WRITEMASK).unwrap(), [0]);
    assert_eq!(gl.get_integers(GL_BLEND).unwrap(), [1]);
    assert_eq!(gl.get_floats(GL_BLEND).unwrap(), [1.0]);
    assert_eq!(gl.get_doubles(GL_COLOR_WRITEMASK).unwrap(), [1.0; 4]);
    // Anything → boolean: false iff zero.
    gl.color(0.25, 0.0, -0.5, 1.0);
    assert_eq!(
        gl.get_booleans(GL_CURRENT_COLOR).unwrap(),
        [true, false, true, true]
    );
    assert_eq!(
        gl.get_booleans(GL_VIEWPORT).unwrap(),
        [false, false, true, true]
    );
    // Enums and integers as floats.
    assert_eq!(gl.get_floats(GL_DEPTH_FUNC).unwrap(), [GL_LESS as f32]);
    assert_eq!(gl.get_floats(GL_VIEWPORT).unwrap(), [0.0, 0.0, 10.0, 6.0]);
    assert_eq!(gl.get_count(GL_VIEWPORT), Some(4));
    assert_eq!(gl.get_count(GL_MODELVIEW_MATRIX), Some(16));
    assert_eq!(gl.get_count(GL_DEPTH_RANGE), Some(2));
    // Defaults of GL 1.5 tables 6.5–6.31 that softgl implements.
    assert_eq!(
        gl.get_integers(GL_CULL_FACE_MODE).unwrap(),
        [GL_BACK as i32]
    );
    assert_eq!(gl.get_integers(GL_FRONT_FACE).unwrap(), [GL_CCW as i32]);
    assert_eq!(gl.get_integers(GL_SHADE_MODEL).unwrap(), [GL_SMOOTH as i32]);
    assert_eq!(
        gl.get_integers(GL_MATRIX_MODE).unwrap(),
        [GL_MODELVIEW as i32]
    );
    assert_eq!(gl.get_integers(GL_PACK_ALIGNMENT).unwrap(), [4]);
    assert_eq!(gl.get_integers(GL_UNPACK_ALIGNMENT).unwrap(), [4]);
    assert_eq!(gl.get_booleans(GL_DITHER).unwrap(), [true]);
    assert_eq!(gl.get_booleans(GL_DEPTH_TEST).unwrap(), [false]);
    assert_eq!(gl.get_floats(GL_CURRENT_NORMAL).unwrap(), [0.0, 0.0, 1.0]);
    assert_eq!(
        gl.get_floats(GL_CURRENT_TEXTURE_COORDS).unwrap(),
        [0.0, 0.0, 0.0, 1.0]
    );
    assert_eq!(gl.get_integers(GL_BLEND_SRC).unwrap(), [GL_ONE as i32]);
    assert_eq!(gl.get_integers(GL_BLEND_DST).unwrap(), [GL_ZERO as i32]);
    assert_eq!(gl.get_doubles(GL_DEPTH_CLEAR_VALUE).unwrap(), [1.0]);
    assert_eq!(gl.get_integers(GL_DEPTH_BITS).unwrap(), [24]);
    assert_eq!(gl.get_integers(GL_STENCIL_BITS).unwrap(), [8]);
    assert_eq!(gl.get_integers(GL_SCISSOR_BOX).unwrap(), [0, 0, 10, 6]);
}

// ---------------------------------------------------------------- flat shading

const RED: [f32; 4] = [1.0, 0.0, 0.0, 1.0];
const GREEN: [f32; 4] = [0.0, 1.0, 0.0, 1.0];
const BLUE: [f32; 4] = [0.0, 0.0, 1.0, 1.0];
const YELLOW: [f32; 4] = [1.0, 1.0, 0.0, 1.0];
const CYAN: [f32; 4] = [0.0, 1.0, 1.0, 1.0];
const MAGENTA: [f32; 4] = [1.0, 0.0, 1.0, 1.0];

fn u8c(c: [f32; 4]) -> [u8; 4] {
    c.map(|v| (v * 255.0) as u8)
}

/// Draws `mode` flat-shaded with vertex i coloured `cols[i]` in a 32×32
/// window and returns the colours at `probes`.
fn flat(mode: Primitive, verts: &[([f32; 2], [f32; 4])], probes: &[(u32, u32)]) -> Vec<[u8; 4]> {
    let mut gl = ctx(32, 32);
    window_coords(&mut gl);
    gl.clear(GL_COLOR_BUFFER_BIT).unwrap();
    gl.shade_model(ShadeModel::Flat).unwrap();
    gl.begin(mode).unwrap();
    for (p, c) in verts {
        gl.color(c[0], c[1], c[2], c[3]);
        gl.vertex(p[0], p[1], 0.0, 1.0);
    }
    gl.end().unwrap();
    let img = gl.read_image();
    probes.iter().map(|&(x, y)| px(&img, x, y)).collect()
}

#[test]
fn flat_shading_uses_the_provoking_vertex_of_table_2_13() {
    // GL 1.5 §2.14.7, table 2.13: the colour of primitive i (from 1) is
    // that of vertex: independent triangle 3i, strip and fan i+2,
    // independent quad 4i, quad strip 2i+2, polygon 1.
    let got = flat(
        Primitive::Triangles,
        &[
            ([0.0, 0.0], RED),
            ([14.0, 0.0], GREEN),
            ([0.0, 14.0], BLUE),
            ([16.0, 16.0], YELLOW),
            ([30.0, 16.0], CYAN),
            ([16.0, 30.0], MAGENTA),
        ],
        &[(3, 3), (19, 19)],
    );
    assert_eq!(got, [u8c(BLUE), u8c(MAGENTA)], "GL_TRIANGLES");

    // Strip v1(0,0) v2(0,20) v3(20,0) v4(20,20): triangle 1 is below the
    // diagonal x + y = 20, triangle 2 above it.
    let square = [
        ([0.0, 0.0], RED),
        ([0.0, 20.0], GREEN),
        ([20.0, 0.0], BLUE),
        ([20.0, 20.0], YELLOW),
    ];
    let got = flat(Primitive::TriangleStrip, &square, &[(5, 5), (15, 15)]);
    assert_eq!(got, [u8c(BLUE), u8c(YELLOW)], "GL_TRIANGLE_STRIP");

    // Fan around v1(0,0): v2(20,0) v3(20,20) v4(0,20); triangle 1 below y = x.
    let fan = [
        ([0.0, 0.0], RED),
        ([20.0, 0.0], GREEN),
        ([20.0, 20.0], BLUE),
        ([0.0, 20.0], YELLOW),
    ];
    let got = flat(Primitive::TriangleFan, &fan, &[(15, 5), (5, 15)]);
    assert_eq!(got, [u8c(BLUE), u8c(YELLOW)], "GL_TRIANGLE_FAN");

    // Two quads; each takes its 4th vertex, both halves of each quad.
    let got = flat(
        Primitive::Quads,
        &[
            ([0.0, 0.0], RED),
            ([14.0, 0.0], GREEN),
            ([14.0, 14.0], BLUE),
            ([0.0, 14.0], YELLOW),
            ([16.0, 16.0], CYAN),
            ([30.0, 16.0], MAGENTA),
            ([30.0, 30.0], RED),
            ([16.0, 30.0], GREEN),
        ],
        &[(10, 3), (3, 10), (27, 19), (19, 27)],
    );
    assert_eq!(
        got,
        [u8c(YELLOW), u8c(YELLOW), u8c(GREEN), u8c(GREEN)],
        "GL_QUADS"
    );

    // Quad strip v1..v6 along x: quad 1 (x < 10) takes v4, quad 2 takes v6.
    let got = flat(
        Primitive::QuadStrip,
        &[
            ([0.0, 0.0], RED),
            ([0.0, 20.0], GREEN),
            ([10.0, 0.0], BLUE),
            ([10.0, 20.0], YELLOW),
            ([20.0, 0.0], CYAN),
            ([20.0, 20.0], MAGENTA),
        ],
        &[(2, 2), (7, 17), (12, 2), (17, 17)],
    );
    assert_eq!(
        got,
        [u8c(YELLOW), u8c(YELLOW), u8c(MAGENTA), u8c(MAGENTA)],
        "GL_QUAD_STRIP"
    );

    // A pentagon takes vertex 1 everywhere.
    let got = flat(
        Primitive::Polygon,
        &[
            ([16.0, 2.0], GREEN),
            ([30.0, 12.0], RED),
            ([24.0, 30.0], BLUE),
            ([8.0, 30.0], YELLOW),
            ([2.0, 12.0], CYAN),
        ],
        &[(16, 4), (27, 13), (16, 27), (5, 13), (16, 16)],
    );
    assert_eq!(got, [u8c(GREEN); 5], "GL_POLYGON");
}

#[test]
fn flat_shading_of_lines() {
    // Table 2.13: independent line i → vertex 2i; strip i → i+1; loop i →
    // i+1, and vertex 1 for the closing segment.
    let got = flat(
        Primitive::Lines,
        &[
            ([2.0, 4.5], RED),
            ([28.0, 4.5], GREEN),
            ([2.0, 10.5], BLUE),
            ([28.0, 10.5], YELLOW),
        ],
        &[(15, 4), (15, 10)],
    );
    assert_eq!(got, [u8c(GREEN), u8c(YELLOW)], "GL_LINES");
    // L-shaped strip (2.5,4.5) → (20.5,4.5) → (20.5,28.5).
    let strip = [
        ([2.5, 4.5], RED),
        ([20.5, 4.5], GREEN),
        ([20.5, 28.5], BLUE),
    ];
    let got = flat(Primitive::LineStrip, &strip, &[(10, 4), (20, 16)]);
    assert_eq!(got, [u8c(GREEN), u8c(BLUE)], "GL_LINE_STRIP");
    // The loop adds (20.5,28.5) → (2.5,4.5), coloured by vertex 1.
    let got = flat(Primitive::LineLoop, &strip, &[(10, 4), (20, 16), (2, 4)]);
    assert_eq!(got[..2], [u8c(GREEN), u8c(BLUE)], "GL_LINE_LOOP");
    let img_closing = flat(Primitive::LineLoop, &strip, &[(11, 16)]);
    // The closing segment passes x = 11.5 at y = 4.5 + 24·(9/18) = 16.5.
    assert_eq!(img_closing, [u8c(RED)], "closing segment of GL_LINE_LOOP");
}

#[test]
fn smooth_shading_interpolates() {
    // Not flat: a red-to-green horizontal gradient over x ∈ [0, 32] has
    // R decreasing and G increasing along the row, at the pixel-centre value.
    let mut gl = ctx(32, 4);
    window_coords(&mut gl);
    gl.begin(Primitive::Quads).unwrap();
    for (x, c) in [(0.0, RED), (32.0, GREEN), (32.0, GREEN), (0.0, RED)]
        .iter()
        .zip([0.0, 0.0, 4.0, 4.0])
        .map(|(&(x, c), y)| ((x, y), c))
    {
        gl.color(c[0], c[1], c[2], c[3]);
        gl.vertex(x.0, x.1, 0.0, 1.0);
    }
    gl.end().unwrap();
    let img = gl.read_image();
    for x in 0..32 {
        let t = (x as f32 + 0.5) / 32.0;
        let p = px(&img, x, 1);
        let (r, g) = (
            (255.0 * (1.0 - t)).round() as i32,
            (255.0 * t).round() as i32,
        );
        assert!(
            (p[0] as i32 - r).abs() <= 1 && (p[1] as i32 - g).abs() <= 1,
            "x = {x}: {p:?}, want ≈ ({r}, {g})"
        );
    }
}

// ---------------------------------------------------------------- face culling

/// A counter-clockwise triangle on the left, a clockwise one on the right
/// (in GL window coordinates); returns whether each was drawn.
fn ccw_cw_drawn(gl: &mut Context) -> (bool, bool) {
    gl.clear(GL_COLOR_BUFFER_BIT).unwrap();
    tri(gl, [[1.0, 1.0], [14.0, 1.0], [1.0, 14.0]]); // CCW
    tri(gl, [[18.0, 1.0], [18.0, 14.0], [31.0, 1.0]]); // CW
    let img = gl.read_image();
    // Probes inside both a triangle and its mirror image about x = 16.
    (px(&img, 8, 3) == WHITE, px(&img, 24, 3) == WHITE)
}

#[test]
fn face_culling_follows_front_face() {
    // GL 1.5 §3.5.1: the sign of the window-coordinate area decides the
    // facing; glFrontFace(GL_CW) makes clockwise triangles front-facing.
    let mut gl = ctx(32, 16);
    window_coords(&mut gl);
    assert_eq!(ccw_cw_drawn(&mut gl), (true, true), "culling disabled");
    gl.enable(Cap::CullFace).unwrap();
    assert_eq!(ccw_cw_drawn(&mut gl), (true, false), "cull back, front CCW");
    gl.front_face(FrontFace::Cw).unwrap();
    assert_eq!(ccw_cw_drawn(&mut gl), (false, true), "cull back, front CW");
    gl.cull_face(Face::Front).unwrap();
    assert_eq!(ccw_cw_drawn(&mut gl), (true, false), "cull front, front CW");
    gl.front_face(FrontFace::Ccw).unwrap();
    assert_eq!(
        ccw_cw_drawn(&mut gl),
        (false, true),
        "cull front, front CCW"
    );
    gl.cull_face(Face::FrontAndBack).unwrap();
    assert_eq!(ccw_cw_drawn(&mut gl), (false, false), "cull both");
    // Facing is decided in window coordinates: a mirroring modelview flips it.
    gl.cull_face(Face::Back).unwrap();
    gl.front_face(FrontFace::Cw).unwrap();
    gl.translate(32.0, 0.0, 0.0).unwrap();
    gl.scale(-1.0, 1.0, 1.0).unwrap();
    // Mirrored about x = 16: the object-CCW triangle lands on the right and
    // is CW in the window, so front; the object-CW one is now a back face.
    // (Deciding in object coordinates would give (true, false).)
    assert_eq!(ccw_cw_drawn(&mut gl), (false, true), "mirrored, front CW");
    gl.disable(Cap::CullFace).unwrap();
    assert_eq!(ccw_cw_drawn(&mut gl), (true, true));
}

#[test]
fn culling_applies_to_quads_and_polygons() {
    let mut gl = ctx(16, 16);
    window_coords(&mut gl);
    gl.enable(Cap::CullFace).unwrap();
    gl.front_face(FrontFace::Cw).unwrap();
    // glRect is (x1,y1) (x2,y1) (x2,y2) (x1,y2): CCW when x1 < x2, y1 < y2.
    gl.rect(2.0, 2.0, 14.0, 14.0).unwrap();
    assert_eq!(px(&gl.read_image(), 8, 8), NONE, "CCW rect culled as back");
    gl.rect(14.0, 2.0, 2.0, 14.0).unwrap();
    assert_eq!(px(&gl.read_image(), 8, 8), WHITE, "CW rect drawn as front");
}

#[test]
fn blend_equations_and_constant_colour_match_llvmpipe_arithmetic() {
    // One pixel: destination (200, 100, 50, 255), then a source blended.
    let mut gl = common::ctx(1, 1);
    let draw = |gl: &mut Context, c: [f32; 4]| {
        gl.begin(Primitive::Points).unwrap();
        gl.color(c[0], c[1], c[2], c[3]);
        gl.vertex(0.0, 0.0, 0.0, 1.0);
        gl.end().unwrap();
    };
    let dst = [200.0 / 255.0, 100.0 / 255.0, 50.0 / 255.0, 1.0];
    let src = [60.0 / 255.0, 180.0 / 255.0, 90.0 / 255.0, 128.0 / 255.0];
    let run = |gl: &mut Context, setup: &dyn Fn(&mut Context)| {
        gl.disable(Cap::Blend).unwrap();
        draw(gl, dst);
        gl.enable(Cap::Blend).unwrap();
        setup(gl);
        draw(gl, src);
        gl.read_image().get_pixel(0, 0).0
    };
    // MIN and MAX ignore the factors.
    let min = run(&mut gl, &|g| g.blend_equation(GL_MIN).unwrap());
    assert_eq!(min, [60, 100, 50, 128]);
    let max = run(&mut gl, &|g| g.blend_equation(GL_MAX).unwrap());
    assert_eq!(max, [200, 180, 90, 255]);
    // SUBTRACT with ONE, ONE saturates at 0.
    let sub = run(&mut gl, &|g| {
        g.blend_equation(GL_FUNC_SUBTRACT).unwrap();
        g.blend_func(BlendFactor::One, BlendFactor::One).unwrap();
    });
    assert_eq!(sub, [0, 80, 40, 0]);
    // CONSTANT_COLOR: mul8(s, c) + mul8(d, 255 − c) with c = unorm8(0.5) = 128.
    let cc = run(&mut gl, &|g| {
        g.blend_equation(GL_FUNC_ADD).unwrap();
        g.blend_color(0.5, 0.5, 0.5, 0.5).unwrap();
        g.blend_func(
            BlendFactor::ConstantColor,
            BlendFactor::OneMinusConstantColor,
        )
        .unwrap();
    });
    let mul8 = |x: u32, y: u32| {
        let t = x * y;
        (t + (t >> 8) + 128) >> 8
    };
    let want: Vec<u8> = [(60, 200), (180, 100), (90, 50), (128, 255)]
        .iter()
        .map(|&(s, d)| (mul8(s, 128) + mul8(d, 127)).min(255) as u8)
        .collect();
    assert_eq!(cc.to_vec(), want);
    assert_eq!(gl.blend_equation(0x1234), Err(Error::InvalidEnum));
    assert_eq!(
        gl.blend_func_separate(
            BlendFactor::One,
            BlendFactor::SrcAlphaSaturate,
            BlendFactor::One,
            BlendFactor::One
        ),
        Err(Error::InvalidEnum)
    );
}
