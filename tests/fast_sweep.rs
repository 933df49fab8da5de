//! The fast fill kernel (src/raster/fast.rs) against the generic fragment
//! path over a sweep of random per-fragment states: depth function and
//! mask, stencil function, reference, masks and the three operations,
//! blend factors and equations (every linear factor, the constant colour),
//! colour masks, flat and smooth shading, perspective and orthographic
//! triangles, on 16- and 64-pixel tiles. The alpha test with GL_ALWAYS
//! changes nothing but routes every triangle through the generic path, so
//! the two renders must give bit-identical colour, depth and stencil
//! buffers.

mod common;

use common::Rng;
use softgl::gl::*;
use softgl::*;

const W: u32 = 97;
const H: u32 = 83;

const FUNCS: [CompareFunc; 8] = [
    CompareFunc::Never,
    CompareFunc::Less,
    CompareFunc::Equal,
    CompareFunc::Lequal,
    CompareFunc::Greater,
    CompareFunc::Notequal,
    CompareFunc::Gequal,
    CompareFunc::Always,
];

const OPS: [u32; 8] = [
    GL_KEEP,
    GL_ZERO,
    GL_REPLACE,
    GL_INCR,
    GL_DECR,
    GL_INVERT,
    GL_INCR_WRAP,
    GL_DECR_WRAP,
];

const FACTORS: [BlendFactor; 14] = [
    BlendFactor::Zero,
    BlendFactor::One,
    BlendFactor::SrcColor,
    BlendFactor::OneMinusSrcColor,
    BlendFactor::DstColor,
    BlendFactor::OneMinusDstColor,
    BlendFactor::SrcAlpha,
    BlendFactor::OneMinusSrcAlpha,
    BlendFactor::DstAlpha,
    BlendFactor::OneMinusDstAlpha,
    BlendFactor::ConstantColor,
    BlendFactor::OneMinusConstantColor,
    BlendFactor::ConstantAlpha,
    BlendFactor::OneMinusConstantAlpha,
];

const EQUATIONS: [u32; 5] = [
    GL_FUNC_ADD,
    GL_FUNC_SUBTRACT,
    GL_FUNC_REVERSE_SUBTRACT,
    GL_MIN,
    GL_MAX,
];

fn pick<T: Copy>(r: &mut Rng, v: &[T]) -> T {
    v[(r.next_u64() % v.len() as u64) as usize]
}

fn coin(r: &mut Rng) -> bool {
    r.next_u64() & 1 == 1
}

/// One random per-fragment state (and the common blends often, as
/// programs use them).
fn random_state(gl: &mut Context, r: &mut Rng) {
    if !r.next_u64().is_multiple_of(4) {
        gl.enable(Cap::DepthTest).unwrap();
    } else {
        gl.disable(Cap::DepthTest).unwrap();
    }
    gl.depth_func(pick(r, &FUNCS)).unwrap();
    gl.depth_mask(!r.next_u64().is_multiple_of(3)).unwrap();
    if coin(r) {
        gl.enable(Cap::StencilTest).unwrap();
    } else {
        gl.disable(Cap::StencilTest).unwrap();
    }
    let mask = |r: &mut Rng| match r.next_u64() % 3 {
        0 => 0xff,
        1 => 0x0f,
        _ => (r.next_u64() & 0xff) as u32,
    };
    let (reference, vmask) = ((r.next_u64() % 260) as i32 - 2, mask(r));
    gl.stencil_func(pick(r, &FUNCS), reference, vmask).unwrap();
    let ops = [pick(r, &OPS), pick(r, &OPS), pick(r, &OPS)];
    gl.stencil_op(ops[0], ops[1], ops[2]).unwrap();
    let wmask = mask(r);
    gl.stencil_mask(wmask).unwrap();
    if !r.next_u64().is_multiple_of(3) {
        gl.enable(Cap::Blend).unwrap();
    } else {
        gl.disable(Cap::Blend).unwrap();
    }
    match r.next_u64() % 4 {
        0 => gl
            .blend_func(BlendFactor::SrcAlpha, BlendFactor::OneMinusSrcAlpha)
            .unwrap(),
        1 => gl.blend_func(BlendFactor::One, BlendFactor::One).unwrap(),
        _ => gl
            .blend_func_separate(
                pick(r, &FACTORS),
                pick(r, &FACTORS),
                pick(r, &FACTORS),
                pick(r, &FACTORS),
            )
            .unwrap(),
    }
    gl.blend_equation(if r.next_u64().is_multiple_of(3) {
        pick(r, &EQUATIONS)
    } else {
        GL_FUNC_ADD
    })
    .unwrap();
    gl.blend_color(r.f(0.0, 1.0), r.f(0.0, 1.0), r.f(0.0, 1.0), r.f(0.0, 1.0))
        .unwrap();
    let m = if r.next_u64().is_multiple_of(4) {
        r.next_u64()
    } else {
        !0
    };
    gl.color_mask(m & 1 != 0, m & 2 != 0, m & 4 != 0, m & 8 != 0)
        .unwrap();
    gl.shade_model(if coin(r) {
        ShadeModel::Flat
    } else {
        ShadeModel::Smooth
    })
    .unwrap();
}

/// Random triangles, orthographic or in perspective (w ≠ 1).
fn triangles(gl: &mut Context, r: &mut Rng, n: usize) {
    let persp = coin(r);
    gl.matrix_mode(MatrixMode::Projection).unwrap();
    gl.load_identity().unwrap();
    if persp {
        gl.frustum(-1.0, 1.0, -1.0, 1.0, 1.0, 10.0).unwrap();
    } else {
        gl.ortho(0.0, W as f64, 0.0, H as f64, -1.0, 1.0).unwrap();
    }
    gl.matrix_mode(MatrixMode::Modelview).unwrap();
    gl.load_identity().unwrap();
    gl.begin(Primitive::Triangles).unwrap();
    for _ in 0..n {
        let (cx, cy) = (r.f(-10.0, W as f32 + 10.0), r.f(-10.0, H as f32 + 10.0));
        for _ in 0..3 {
            gl.color(r.f(-0.1, 1.1), r.f(0.0, 1.0), r.f(0.0, 1.0), r.f(0.0, 1.0));
            let (x, y) = (cx + r.f(-35.0, 35.0), cy + r.f(-35.0, 35.0));
            if persp {
                let z = r.f(1.5, 8.0);
                let (nx, ny) = (x / W as f32 * 2.0 - 1.0, y / H as f32 * 2.0 - 1.0);
                gl.vertex(nx * z, ny * z, -z, 1.0);
            } else {
                gl.vertex(x, y, r.f(-0.99, 0.99), 1.0);
            }
        }
    }
    gl.end().unwrap();
}

struct Buffers {
    color: Vec<u8>,
    depth: Vec<u32>,
    stencil: Vec<u8>,
}

fn render(seed: u64, generic: bool) -> Buffers {
    let mut gl = Context::builder(W, H)
        .depth_bits(24)
        .stencil_bits(8)
        .threads(2)
        // Small tiles put many triangle edges through tiles; large ones
        // give the kernel rows long enough to limit to the edges' span.
        .tile_size(if seed.is_multiple_of(2) { 16 } else { 64 })
        .build()
        .unwrap();
    if generic {
        gl.enable(Cap::AlphaTest).unwrap();
        gl.alpha_func(CompareFunc::Always, 0.0).unwrap();
    }
    let mut r = Rng(seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1);
    gl.clear_color(r.f(0.0, 1.0), r.f(0.0, 1.0), r.f(0.0, 1.0), r.f(0.0, 1.0));
    // Values at the ends, where INCR and DECR saturate and the _WRAP forms wrap.
    let any = (r.next_u64() & 0xff) as i32;
    let s0 = pick(&mut r, &[0, 1, 254, 255, any]);
    gl.clear_stencil(s0).unwrap();
    gl.clear_depth(r.f(0.3, 1.0) as f64).unwrap();
    gl.clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT)
        .unwrap();
    // Varied destination values first, then the state under test.
    for _ in 0..4 {
        random_state(&mut gl, &mut r);
        triangles(&mut gl, &mut r, 12);
    }
    gl.finish().unwrap();
    let color = gl.read_image().into_raw();
    let depth = gl.depth_buffer();
    let n = gl.read_pixels_size(
        W as i32,
        H as i32,
        PixelFormat::StencilIndex,
        PixelType::UnsignedByte,
    );
    let mut stencil = vec![0u8; n];
    gl.read_pixels(
        0,
        0,
        W as i32,
        H as i32,
        PixelFormat::StencilIndex,
        PixelType::UnsignedByte,
        &mut stencil,
    )
    .unwrap();
    Buffers {
        color,
        depth,
        stencil,
    }
}

#[test]
fn fast_kernel_matches_the_generic_path_over_random_states() {
    let _guard = SWITCH.lock().unwrap_or_else(|e| e.into_inner());
    sweep();
}

/// The same with the kernel's portable forms (the AVX2 ones turned off), as
/// a machine without AVX2 runs it. One test function, so that the switch
/// (process-wide) is held by one of them at a time.
#[test]
fn portable_kernel_matches_the_generic_path_too() {
    let _guard = SWITCH.lock().unwrap_or_else(|e| e.into_inner());
    softgl::set_simd_kernels(false);
    let r = std::panic::catch_unwind(sweep);
    softgl::set_simd_kernels(true);
    r.unwrap();
}

static SWITCH: std::sync::Mutex<()> = std::sync::Mutex::new(());

fn sweep() {
    for seed in 0..150 {
        let (fast, slow) = (render(seed, false), render(seed, true));
        assert!(fast.color == slow.color, "seed {seed}: colour differs");
        assert!(fast.depth == slow.depth, "seed {seed}: depth differs");
        assert!(fast.stencil == slow.stencil, "seed {seed}: stencil differs");
    }
}
