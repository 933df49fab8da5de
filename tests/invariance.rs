//! The image does not depend on how the rasterizer splits the work: every
//! scene rendered with threads ∈ {1, 2, 3, 8} × tile size ∈ {8, 16, 64, 256}
//! gives a colour buffer and a depth buffer bit-identical to the
//! single-threaded, 64-pixel-tile render (GL 1.5 Appendix A, rule 1: the same
//! GL state and commands give the same fragments).

mod common;

use common::{window_coords, Rng};
use softgl::gl::*;
use softgl::*;

const W: u32 = 203;
const H: u32 = 157;
const THREADS: [usize; 4] = [1, 2, 3, 8];
const TILES: [u32; 4] = [8, 16, 64, 256];

/// A scene: GL commands drawn into a fresh W × H context.
type Scene = fn(&mut Context);

const SCENES: [(&str, Scene); 5] = [
    ("smooth_depth_triangles", smooth_depth_triangles),
    ("clipped_perspective", clipped_perspective),
    ("lines_points", lines_points),
    ("scissor_blend", scissor_blend),
    ("polygon_modes", polygon_modes),
];

struct Frame {
    color: Vec<u8>,
    depth: Vec<u32>,
}

fn render(threads: usize, tile: u32, scene: Scene) -> Frame {
    let mut gl = Context::builder(W, H)
        .depth_bits(24)
        .stencil_bits(8)
        .threads(threads)
        .tile_size(tile)
        .build()
        .unwrap();
    assert_eq!(gl.threads(), threads);
    scene(&mut gl);
    assert_eq!(gl.get_error(), None);
    gl.finish().unwrap();
    Frame {
        color: gl.read_image().into_raw(),
        depth: gl.depth_buffer(),
    }
}

/// Renders `scene` in every configuration and compares with the reference.
/// `min_colors`: the reference must contain at least that many distinct
/// colours (so that a blank or trivial scene cannot pass).
fn check(name: &str, scene: Scene, min_colors: usize) {
    let base = render(1, 64, scene);
    let colors: std::collections::HashSet<&[u8]> = base.color.chunks_exact(4).collect();
    assert!(
        colors.len() >= min_colors,
        "{name}: only {} distinct colours; the scene is too trivial to test anything",
        colors.len()
    );
    let depths: std::collections::HashSet<u32> = base.depth.iter().copied().collect();
    assert!(
        depths.len() > 1 || name == "lines_points",
        "{name}: flat depth"
    );
    for threads in THREADS {
        for tile in TILES {
            if (threads, tile) == (1, 64) {
                continue;
            }
            let f = render(threads, tile, scene);
            if let Some(i) = (0..base.color.len()).find(|&i| base.color[i] != f.color[i]) {
                let p = i / 4;
                panic!(
                    "{name}: colour differs with {threads} threads, tile {tile}, at pixel ({}, {} from top): {:?} vs {:?}",
                    p % W as usize,
                    p / W as usize,
                    &base.color[p * 4..p * 4 + 4],
                    &f.color[p * 4..p * 4 + 4]
                );
            }
            if let Some(i) = (0..base.depth.len()).find(|&i| base.depth[i] != f.depth[i]) {
                panic!(
                    "{name}: depth differs with {threads} threads, tile {tile}, at value {i}: {:#x} vs {:#x}",
                    base.depth[i], f.depth[i]
                );
            }
        }
    }
}

/// 400 overlapping smooth-shaded triangles at random depths, depth-tested.
fn smooth_depth_triangles(gl: &mut Context) {
    let mut r = Rng(0x9E37_79B9_7F4A_7C15);
    gl.clear_color(0.1, 0.1, 0.1, 1.0);
    gl.clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT).unwrap();
    gl.enable(Cap::DepthTest).unwrap();
    gl.depth_func(CompareFunc::Lequal).unwrap();
    window_coords(gl);
    gl.begin(Primitive::Triangles).unwrap();
    for _ in 0..400 {
        let (cx, cy) = (r.f(-20.0, W as f32 + 20.0), r.f(-20.0, H as f32 + 20.0));
        for _ in 0..3 {
            gl.color(r.f(0.0, 1.0), r.f(0.0, 1.0), r.f(0.0, 1.0), 1.0);
            gl.vertex(
                cx + r.f(-40.0, 40.0),
                cy + r.f(-40.0, 40.0),
                r.f(-0.99, 0.99),
                1.0,
            );
        }
    }
    gl.end().unwrap();
    // A fan and a strip sharing edges, on top, with GL_GREATER to pass behind.
    gl.depth_func(CompareFunc::Greater).unwrap();
    gl.begin(Primitive::TriangleFan).unwrap();
    gl.color(1.0, 1.0, 1.0, 1.0);
    gl.vertex(101.3, 77.7, 0.2, 1.0);
    for k in 0..=24 {
        let a = k as f32 / 24.0 * std::f32::consts::TAU;
        gl.color(0.5 + 0.5 * a.cos(), 0.5 + 0.5 * a.sin(), 0.3, 1.0);
        gl.vertex(
            101.3 + 60.0 * a.cos(),
            77.7 + 50.0 * a.sin(),
            -0.5 + 0.04 * k as f32,
            1.0,
        );
    }
    gl.end().unwrap();
}

/// Perspective geometry crossing the near plane and the sides of the view
/// volume, with an off-centre viewport partly outside the window and a
/// narrowed depth range; culling on.
fn clipped_perspective(gl: &mut Context) {
    let mut r = Rng(12345);
    gl.clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT).unwrap();
    gl.enable(Cap::DepthTest).unwrap();
    gl.viewport(-17, 9, 230, 170).unwrap();
    gl.depth_range(0.1, 0.9).unwrap();
    gl.matrix_mode(MatrixMode::Projection).unwrap();
    gl.load_identity().unwrap();
    gl.frustum(-0.6, 0.7, -0.5, 0.45, 0.5, 40.0).unwrap();
    gl.matrix_mode(MatrixMode::Modelview).unwrap();
    gl.load_identity().unwrap();
    gl.translate(0.0, 0.0, -6.0).unwrap();
    gl.rotate(33.0, 1.0, 0.7, 0.2).unwrap();
    // A big ground quad strip that passes through the eye plane.
    gl.begin(Primitive::QuadStrip).unwrap();
    for k in 0..12 {
        let z = -30.0 + 5.0 * k as f32;
        gl.color(k as f32 / 12.0, 0.4, 1.0 - k as f32 / 12.0, 1.0);
        gl.vertex(-9.0, -1.5, z, 1.0);
        gl.color(0.2, k as f32 / 12.0, 0.6, 1.0);
        gl.vertex(9.0, -1.5, z, 1.0);
    }
    gl.end().unwrap();
    gl.enable(Cap::CullFace).unwrap();
    // Cubes of quads, some straddling the near plane.
    for _ in 0..14 {
        gl.push_matrix().unwrap();
        gl.translate(r.f(-4.0, 4.0), r.f(-2.0, 2.0), r.f(-8.0, 6.5))
            .unwrap();
        gl.rotate(r.f(0.0, 360.0), r.f(-1.0, 1.0), r.f(-1.0, 1.0), 1.0)
            .unwrap();
        let s = r.f(0.4, 1.5);
        gl.scale(s, s, s).unwrap();
        cube(gl, &mut r);
        gl.pop_matrix().unwrap();
    }
    gl.disable(Cap::CullFace).unwrap();
    // Triangles with vertices behind the eye (w < 0) and far outside.
    gl.begin(Primitive::Triangles).unwrap();
    for _ in 0..30 {
        for _ in 0..3 {
            gl.color(r.f(0.0, 1.0), r.f(0.0, 1.0), r.f(0.0, 1.0), 1.0);
            gl.vertex(r.f(-30.0, 30.0), r.f(-20.0, 20.0), r.f(-40.0, 12.0), 1.0);
        }
    }
    gl.end().unwrap();
    gl.shade_model(ShadeModel::Flat).unwrap();
    gl.begin(Primitive::Polygon).unwrap();
    for k in 0..7 {
        let a = k as f32 / 7.0 * std::f32::consts::TAU;
        gl.color(a.sin().abs(), 0.9, a.cos().abs(), 1.0);
        gl.vertex(3.0 * a.cos(), 3.0 * a.sin(), 5.9, 1.0);
    }
    gl.end().unwrap();
}

fn cube(gl: &mut Context, r: &mut Rng) {
    const F: [[[f32; 3]; 4]; 6] = [
        [[-1., -1., 1.], [1., -1., 1.], [1., 1., 1.], [-1., 1., 1.]],
        [
            [1., -1., -1.],
            [-1., -1., -1.],
            [-1., 1., -1.],
            [1., 1., -1.],
        ],
        [
            [-1., -1., -1.],
            [-1., -1., 1.],
            [-1., 1., 1.],
            [-1., 1., -1.],
        ],
        [[1., -1., 1.], [1., -1., -1.], [1., 1., -1.], [1., 1., 1.]],
        [[-1., 1., 1.], [1., 1., 1.], [1., 1., -1.], [-1., 1., -1.]],
        [
            [-1., -1., -1.],
            [1., -1., -1.],
            [1., -1., 1.],
            [-1., -1., 1.],
        ],
    ];
    gl.begin(Primitive::Quads).unwrap();
    for face in F {
        for v in face {
            gl.color(r.f(0.0, 1.0), r.f(0.0, 1.0), r.f(0.0, 1.0), 1.0);
            gl.vertex(v[0], v[1], v[2], 1.0);
        }
    }
    gl.end().unwrap();
}

/// Points, lines, strips and loops (smooth and flat), many crossing tile
/// boundaries and the window edges.
fn lines_points(gl: &mut Context) {
    let mut r = Rng(777);
    gl.clear_color(0.0, 0.0, 0.2, 1.0);
    gl.clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT).unwrap();
    window_coords(gl);
    gl.begin(Primitive::Points).unwrap();
    for _ in 0..3000 {
        gl.color(r.f(0.0, 1.0), r.f(0.0, 1.0), r.f(0.0, 1.0), 1.0);
        gl.vertex(
            r.f(-2.0, W as f32 + 2.0),
            r.f(-2.0, H as f32 + 2.0),
            0.0,
            1.0,
        );
    }
    gl.end().unwrap();
    gl.begin(Primitive::Lines).unwrap();
    for _ in 0..300 {
        for _ in 0..2 {
            gl.color(r.f(0.0, 1.0), r.f(0.0, 1.0), r.f(0.0, 1.0), 1.0);
            gl.vertex(
                r.f(-30.0, W as f32 + 30.0),
                r.f(-30.0, H as f32 + 30.0),
                r.f(-1.0, 1.0),
                1.0,
            );
        }
    }
    gl.end().unwrap();
    gl.shade_model(ShadeModel::Flat).unwrap();
    gl.begin(Primitive::LineStrip).unwrap();
    for k in 0..200 {
        let t = k as f32 * 0.11;
        gl.color(k as f32 / 200.0, 1.0 - k as f32 / 200.0, 0.5, 1.0);
        gl.vertex(
            101.0 + 90.0 * t.cos() * (t * 0.3).sin(),
            78.0 + 70.0 * t.sin(),
            0.0,
            1.0,
        );
    }
    gl.end().unwrap();
    gl.shade_model(ShadeModel::Smooth).unwrap();
    gl.begin(Primitive::LineLoop).unwrap();
    for k in 0..9 {
        let a = k as f32 / 9.0 * std::f32::consts::TAU;
        gl.color(1.0, k as f32 / 9.0, 0.0, 1.0);
        gl.vertex(60.5 + 55.0 * a.cos(), 80.5 + 55.0 * a.sin(), 0.0, 1.0);
    }
    gl.end().unwrap();
    // Axis-aligned lines exactly on tile boundaries and pixel edges.
    gl.begin(Primitive::Lines).unwrap();
    for x in [8.0f32, 16.0, 64.0, 128.0, 200.5] {
        gl.color(1.0, 1.0, 1.0, 1.0);
        gl.vertex(x, 0.0, 0.0, 1.0);
        gl.vertex(x, H as f32, 0.0, 1.0);
    }
    for y in [8.0f32, 32.0, 64.5, 128.0] {
        gl.vertex(0.0, y, 0.0, 1.0);
        gl.vertex(W as f32, y, 0.0, 1.0);
    }
    gl.end().unwrap();
}

/// Scissored clears (some partly outside the window), additive blending of
/// overlapping triangles, colour and depth masks, a readback mid-frame.
fn scissor_blend(gl: &mut Context) {
    let mut r = Rng(4242);
    gl.clear_color(0.05, 0.0, 0.1, 0.5);
    gl.clear_depth(0.7).unwrap();
    gl.clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT).unwrap();
    gl.enable(Cap::ScissorTest).unwrap();
    for (x, y, w, h) in [
        (-10, -10, 50, 40),
        (7, 13, 100, 3),
        (150, 100, 90, 90),
        (63, 0, 2, 157),
        (31, 31, 33, 33),
    ] {
        gl.scissor(x, y, w, h).unwrap();
        gl.clear_color(r.f(0.0, 1.0), r.f(0.0, 1.0), r.f(0.0, 1.0), 1.0);
        gl.clear_depth(r.f(0.0, 1.0) as f64).unwrap();
        gl.clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT).unwrap();
    }
    // A read in the middle flushes the scene; drawing continues after it.
    let mut probe = [0u8; 4];
    gl.read_pixels(
        40,
        14,
        1,
        1,
        PixelFormat::Rgba,
        PixelType::UnsignedByte,
        &mut probe,
    )
    .unwrap();
    gl.scissor(5, 3, 190, 150).unwrap();
    window_coords(gl);
    gl.enable(Cap::Blend).unwrap();
    gl.blend_func(BlendFactor::One, BlendFactor::One).unwrap();
    gl.enable(Cap::DepthTest).unwrap();
    gl.depth_mask(false).unwrap();
    gl.begin(Primitive::Triangles).unwrap();
    for _ in 0..250 {
        let (cx, cy) = (r.f(0.0, W as f32), r.f(0.0, H as f32));
        for _ in 0..3 {
            gl.color(r.f(0.0, 0.3), r.f(0.0, 0.3), r.f(0.0, 0.3), r.f(0.0, 1.0));
            gl.vertex(
                cx + r.f(-35.0, 35.0),
                cy + r.f(-35.0, 35.0),
                r.f(-1.0, 0.8),
                1.0,
            );
        }
    }
    gl.end().unwrap();
    gl.depth_mask(true).unwrap();
    gl.blend_func(BlendFactor::SrcAlpha, BlendFactor::OneMinusSrcAlpha)
        .unwrap();
    gl.color_mask(true, false, true, true).unwrap();
    for k in 0..20 {
        let x = 10.0 + 9.3 * k as f32;
        gl.color(0.9, 0.9, 0.1, 0.05 * k as f32);
        gl.rect(x, 20.0, x + 14.0, 140.0).unwrap();
    }
    gl.color_mask(true, true, true, true).unwrap();
    gl.disable(Cap::Blend).unwrap();
    gl.scissor(100, 50, 37, 41).unwrap();
    gl.clear_color(0.0, 1.0, 0.0, 1.0);
    gl.clear(GL_COLOR_BUFFER_BIT).unwrap();
}

/// Polygon modes LINE/POINT with offset, the window-aligned stipple and a
/// user clip plane, over smooth depth-tested triangles.
fn polygon_modes(gl: &mut Context) {
    window_coords(gl);
    gl.enable(Cap::DepthTest).unwrap();
    gl.clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT).unwrap();
    let mut pat = [0u8; 128];
    for (i, b) in pat.iter_mut().enumerate() {
        *b = (i as u8).wrapping_mul(37) ^ 0x5a;
    }
    gl.polygon_stipple(&pat).unwrap();
    gl.clip_plane(GL_CLIP_PLANE0 + 1, [-1.0, 0.3, 0.0, 170.0])
        .unwrap();
    let mut r = Rng(7);
    for k in 0..60 {
        let mode = [PolygonMode::Fill, PolygonMode::Line, PolygonMode::Point][k % 3];
        gl.polygon_mode(Face::Front, mode).unwrap();
        gl.polygon_mode(Face::Back, [PolygonMode::Line, PolygonMode::Fill][k % 2])
            .unwrap();
        let stipple = k % 4 == 0;
        let clip = k % 5 < 2;
        let cap = |gl: &mut Context, c: Cap, on: bool| {
            if on {
                gl.enable(c).unwrap()
            } else {
                gl.disable(c).unwrap()
            }
        };
        cap(gl, Cap::PolygonStipple, stipple);
        cap(gl, Cap::ClipPlane(1), clip);
        cap(gl, Cap::PolygonOffset(1), k % 3 == 1);
        gl.polygon_offset(1.0, -2.0).unwrap();
        gl.begin(Primitive::Polygon).unwrap();
        let (cx, cy) = (r.f(0.0, W as f32), r.f(0.0, H as f32));
        for i in 0..5 {
            let a = i as f32 * 1.2566 + r.f(0.0, 0.4);
            gl.color(r.f(0.0, 1.0), r.f(0.0, 1.0), r.f(0.0, 1.0), 1.0);
            gl.edge_flag(i != 3 || k % 7 != 0);
            let rad = r.f(10.0, 45.0);
            gl.vertex(cx + rad * a.cos(), cy + rad * a.sin(), r.f(-0.9, 0.9), 1.0);
        }
        gl.end().unwrap();
    }
}

#[test]
fn polygon_modes_invariant() {
    check("polygon_modes", polygon_modes, 1000);
}

#[test]
fn smooth_depth_triangles_invariant() {
    check("smooth_depth_triangles", smooth_depth_triangles, 2000);
}

#[test]
fn clipped_perspective_invariant() {
    check("clipped_perspective", clipped_perspective, 500);
}

#[test]
fn lines_points_invariant() {
    check("lines_points", lines_points, 1000);
}

#[test]
fn scissor_blend_invariant() {
    check("scissor_blend", scissor_blend, 1000);
}

#[test]
fn repeated_renders_are_identical() {
    // Same configuration twice (threads racing differently each run).
    for scene in [smooth_depth_triangles, scissor_blend] {
        let a = render(8, 8, scene);
        let b = render(8, 8, scene);
        assert!(a.color == b.color && a.depth == b.depth);
    }
}

#[test]
#[ignore = "writes the reference renders to target/invariance/ for a person to look at"]
fn dump_scenes() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("target/invariance");
    std::fs::create_dir_all(&dir).unwrap();
    for (name, scene) in SCENES {
        let f = render(1, 64, scene);
        image::RgbaImage::from_raw(W, H, f.color)
            .unwrap()
            .save(dir.join(format!("{name}.png")))
            .unwrap();
    }
}

/// The fast fill kernel (src/raster/fast.rs: untextured, depth test, colour
/// mask, linear blending) and the generic fragment path give the same
/// image: the alpha test with GL_ALWAYS changes nothing but routes every
/// triangle through the generic path. Opaque, and blended with a
/// translucent colour ramp.
#[test]
fn fast_kernel_matches_the_generic_path() {
    fn generic(gl: &mut Context) {
        gl.enable(Cap::AlphaTest).unwrap();
        gl.alpha_func(CompareFunc::Always, 0.0).unwrap();
    }
    fn blended(gl: &mut Context) {
        smooth_depth_triangles(gl);
        gl.enable(Cap::Blend).unwrap();
        gl.blend_func_separate(
            BlendFactor::SrcAlpha,
            BlendFactor::OneMinusSrcAlpha,
            BlendFactor::One,
            BlendFactor::DstColor,
        )
        .unwrap();
        gl.disable(Cap::DepthTest).unwrap();
        gl.color(0.2, 0.9, 0.4, 0.3);
        gl.rect(10.0, 10.0, 150.0, 120.0).unwrap();
        gl.begin(Primitive::Triangles).unwrap();
        for (x, y, a) in [(5.0, 150.0, 0.0), (200.0, 140.0, 1.0), (100.0, 3.0, 0.6)] {
            gl.color(a, 1.0 - a, 0.5, a);
            gl.vertex(x, y, 0.0, 1.0);
        }
        gl.end().unwrap();
    }
    fn stenciled(gl: &mut Context) {
        gl.enable(Cap::StencilTest).unwrap();
        gl.clear_stencil(1).unwrap();
        gl.clear(GL_STENCIL_BUFFER_BIT).unwrap();
        gl.stencil_func(CompareFunc::Lequal, 1, 0x3).unwrap();
        gl.stencil_op(GL_DECR, GL_INCR_WRAP, GL_INCR).unwrap();
        smooth_depth_triangles(gl);
        gl.stencil_func(CompareFunc::Equal, 2, 0xff).unwrap();
        gl.stencil_op(GL_KEEP, GL_KEEP, GL_INVERT).unwrap();
        gl.disable(Cap::DepthTest).unwrap();
        gl.color(1.0, 1.0, 0.0, 1.0);
        gl.rect(0.0, 0.0, W as f32, H as f32).unwrap();
    }
    type Draw = fn(&mut Context);
    let scenes: [(&str, Draw); 4] = [
        ("smooth_depth_triangles", smooth_depth_triangles),
        ("clipped_perspective", clipped_perspective),
        ("blended", blended),
        ("stenciled", stenciled),
    ];
    for (name, scene) in scenes {
        for masked in [false, true] {
            let run = |route: fn(&mut Context)| {
                let mut gl = Context::builder(W, H)
                    .depth_bits(24)
                    .stencil_bits(8)
                    .threads(2)
                    .tile_size(16)
                    .build()
                    .unwrap();
                route(&mut gl);
                if masked {
                    gl.color_mask(true, false, true, true).unwrap();
                }
                scene(&mut gl);
                gl.finish().unwrap();
                (gl.read_image().into_raw(), gl.depth_buffer())
            };
            let fast = run(|_| {});
            let slow = run(generic);
            assert!(
                fast == slow,
                "{name} (colour mask {masked}): fast kernel differs"
            );
        }
    }
}

/// Rasterizing a scene part-way through a batch (a full scene is flushed
/// inside glEnd's primitive loop) changes nothing: every scene rendered
/// with scenes of 1 and 7 primitives equals the default render.
#[test]
fn mid_batch_flushes_are_invariant() {
    for (name, scene) in SCENES {
        let frame = |limit: Option<usize>| {
            let mut b = Context::builder(W, H)
                .depth_bits(24)
                .stencil_bits(8)
                .threads(2)
                .tile_size(16);
            if let Some(n) = limit {
                b = b.scene_prims(n);
            }
            let mut gl = b.build().unwrap();
            scene(&mut gl);
            gl.finish().unwrap();
            (gl.read_image().into_raw(), gl.depth_buffer())
        };
        let reference = frame(None);
        for n in [1, 7] {
            assert!(
                frame(Some(n)) == reference,
                "{name}: scenes of {n} primitives differ"
            );
        }
    }
}
