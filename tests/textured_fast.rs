//! The 8-lane textured kernel (src/raster/textured/fast.rs: one 2D RGBA8
//! texture, REPEAT / CLAMP_TO_EDGE, MODULATE / REPLACE / DECAL, no fog)
//! and the general textured path give the same image, for every filter
//! pair, wrap mode, environment and base format: fog of density 0
//! (GL_EXP: f = 1, so C = 1·C + 0·Cf exactly) changes nothing but routes
//! every fragment through the general path.

mod common;

use common::Rng;
use softgl::gl::*;
use softgl::*;

const W: u32 = 61;
const H: u32 = 47;

const FILTERS: [u32; 6] = [
    GL_NEAREST,
    GL_LINEAR,
    GL_NEAREST_MIPMAP_NEAREST,
    GL_LINEAR_MIPMAP_NEAREST,
    GL_NEAREST_MIPMAP_LINEAR,
    GL_LINEAR_MIPMAP_LINEAR,
];

/// A mipmapped `size`×`size` texture (non-square when `tall`) whose levels
/// have different patterns, uploaded as `internal` from RGBA bytes.
fn texture(gl: &mut Context, internal: u32, size: i32, tall: bool) {
    let mut r = Rng(99);
    let (mut w, mut h) = (size, if tall { size * 2 } else { size });
    let mut level = 0;
    loop {
        let mut data = Vec::new();
        for j in 0..h {
            for i in 0..w {
                let v = (r.next_u64() >> 24) as u8;
                let chk = (((i + j) & 1) * 255) as u8;
                data.extend([v, chk, (level * 50) as u8, v ^ chk]);
            }
        }
        let p = PixelData {
            format: PixelFormat::Rgba,
            ty: PixelType::UnsignedByte,
            data: Some(&data),
        };
        gl.tex_image(
            ImageTarget::Tex(TexTarget::T2D, 0),
            level,
            internal as i32,
            [w, h, 1],
            0,
            &p,
        )
        .unwrap();
        if w == 1 && h == 1 {
            break;
        }
        w = (w / 2).max(1);
        h = (h / 2).max(1);
        level += 1;
    }
}

/// Tilted, perspective planes with coordinates beyond [0, 1] (magnified
/// near the eye, minified far away), a triangle fan with colours, and a
/// few lines.
fn scene(gl: &mut Context, flat: bool) {
    let mut r = Rng(4242);
    gl.clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT).unwrap();
    gl.enable(Cap::DepthTest).unwrap();
    gl.matrix_mode(MatrixMode::Projection).unwrap();
    gl.load_identity().unwrap();
    gl.frustum(-0.6, 0.6, -0.45, 0.45, 0.5, 60.0).unwrap();
    gl.matrix_mode(MatrixMode::Modelview).unwrap();
    gl.load_identity().unwrap();
    if flat {
        gl.shade_model(ShadeModel::Flat).unwrap();
    }
    for k in 0..3 {
        gl.push_matrix().unwrap();
        gl.translate(0.0, -1.0 + k as f32 * 0.4, -3.0).unwrap();
        gl.rotate(-70.0 + 15.0 * k as f32, 1.0, 0.1 * k as f32, 0.0)
            .unwrap();
        gl.begin(Primitive::Quads).unwrap();
        let t = 6.0 + 3.0 * k as f32;
        let o = -1.3 * k as f32;
        for (s, tt, x, z) in [
            (o, o, -4.0, 2.0),
            (t, o, 4.0, 2.0),
            (t, t, 4.0, -40.0),
            (o, t, -4.0, -40.0),
        ] {
            gl.color(r.f(0.3, 1.0), r.f(0.3, 1.0), r.f(0.3, 1.0), r.f(0.2, 1.0));
            gl.tex_coord(s, tt, 0.0, 1.0);
            gl.vertex(x, 0.0, z, 1.0);
        }
        gl.end().unwrap();
        gl.pop_matrix().unwrap();
    }
    // Near the eye, with q ≠ 1 and random coordinates.
    gl.begin(Primitive::Triangles).unwrap();
    for _ in 0..12 {
        for _ in 0..3 {
            let q = r.f(0.5, 2.0);
            gl.color(r.f(0.0, 1.0), r.f(0.0, 1.0), r.f(0.0, 1.0), r.f(0.0, 1.0));
            gl.tex_coord(r.f(-2.0, 2.0) * q, r.f(-2.0, 2.0) * q, 0.0, q);
            gl.vertex(r.f(-1.5, 1.5), r.f(-1.0, 1.0), r.f(-4.0, -1.0), 1.0);
        }
    }
    gl.end().unwrap();
    gl.begin(Primitive::Lines).unwrap();
    for _ in 0..6 {
        for _ in 0..2 {
            gl.tex_coord(r.f(-3.0, 3.0), r.f(-3.0, 3.0), 0.0, 1.0);
            gl.vertex(r.f(-1.5, 1.5), r.f(-1.0, 1.0), r.f(-8.0, -1.0), 1.0);
        }
    }
    gl.end().unwrap();
}

struct Case {
    internal: u32,
    min: u32,
    mag: u32,
    wrap: [u32; 2],
    env: u32,
    tall: bool,
    flat: bool,
    /// Base level, GL_TEXTURE_LOD_BIAS, GL_TEXTURE_MIN/MAX_LOD.
    lod: (i32, f32, f32, f32),
}

fn render(c: &Case, general: bool) -> (Vec<u8>, Vec<u32>) {
    let mut gl = Context::builder(W, H)
        .depth_bits(24)
        .threads(2)
        .tile_size(16)
        .build()
        .unwrap();
    texture(&mut gl, c.internal, 32, c.tall);
    let f = |v: u32| [v as f32];
    let t = TexTarget::T2D;
    gl.tex_parameter(t, GL_TEXTURE_MIN_FILTER, &f(c.min))
        .unwrap();
    gl.tex_parameter(t, GL_TEXTURE_MAG_FILTER, &f(c.mag))
        .unwrap();
    gl.tex_parameter(t, GL_TEXTURE_WRAP_S, &f(c.wrap[0]))
        .unwrap();
    gl.tex_parameter(t, GL_TEXTURE_WRAP_T, &f(c.wrap[1]))
        .unwrap();
    let (base, bias, lo, hi) = c.lod;
    gl.tex_parameter(t, GL_TEXTURE_BASE_LEVEL, &[base as f32])
        .unwrap();
    gl.tex_parameter(t, GL_TEXTURE_LOD_BIAS, &[bias]).unwrap();
    gl.tex_parameter(t, GL_TEXTURE_MIN_LOD, &[lo]).unwrap();
    gl.tex_parameter(t, GL_TEXTURE_MAX_LOD, &[hi]).unwrap();
    gl.tex_env(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, &f(c.env))
        .unwrap();
    gl.enable(Cap::Texture(t)).unwrap();
    if general {
        gl.enable(Cap::Fog).unwrap();
        gl.fog(GL_FOG_MODE, &f(GL_EXP)).unwrap();
        gl.fog(GL_FOG_DENSITY, &[0.0]).unwrap();
    }
    scene(&mut gl, c.flat);
    gl.finish().unwrap();
    (gl.read_image().into_raw(), gl.depth_buffer())
}

fn check(c: &Case, what: &str) {
    let fast = render(c, false);
    let slow = render(c, true);
    let differ = fast
        .0
        .chunks(4)
        .zip(slow.0.chunks(4))
        .filter(|(a, b)| a != b)
        .count();
    assert!(
        differ == 0 && fast.1 == slow.1,
        "{what}: {differ} pixels differ"
    );
    // The scene is textured (many colours), so the comparison means
    // something; DECAL passes fragments of other formats on unchanged.
    let pass_on = c.env == GL_DECAL && !matches!(c.internal, GL_RGB | GL_RGBA);
    let mut colours: Vec<&[u8]> = fast.0.chunks(4).collect();
    colours.sort();
    colours.dedup();
    let want = if pass_on { 5 } else { 40 };
    assert!(
        colours.len() > want,
        "{what}: only {} colours",
        colours.len()
    );
}

#[test]
fn filters_and_wraps_match_the_general_path() {
    for min in FILTERS {
        for mag in [GL_NEAREST, GL_LINEAR] {
            for wrap in [
                [GL_REPEAT, GL_REPEAT],
                [GL_CLAMP_TO_EDGE, GL_CLAMP_TO_EDGE],
                [GL_REPEAT, GL_CLAMP_TO_EDGE],
            ] {
                let c = Case {
                    internal: GL_RGB,
                    min,
                    mag,
                    wrap,
                    env: GL_MODULATE,
                    tall: wrap[0] != wrap[1],
                    flat: false,
                    lod: (0, 0.0, -1000.0, 1000.0),
                };
                check(&c, &format!("min {min:#x} mag {mag:#x} wrap {wrap:x?}"));
            }
        }
    }
}

#[test]
fn environments_and_formats_match_the_general_path() {
    for env in [GL_MODULATE, GL_REPLACE, GL_DECAL] {
        for internal in [
            GL_RGB,
            GL_RGBA,
            GL_LUMINANCE,
            GL_LUMINANCE_ALPHA,
            GL_ALPHA,
            GL_INTENSITY,
        ] {
            for flat in [false, true] {
                let c = Case {
                    internal,
                    min: GL_LINEAR_MIPMAP_LINEAR,
                    mag: GL_LINEAR,
                    wrap: [GL_REPEAT, GL_REPEAT],
                    env,
                    tall: false,
                    flat,
                    lod: (0, 0.0, -1000.0, 1000.0),
                };
                check(
                    &c,
                    &format!("env {env:#x} format {internal:#x} flat {flat}"),
                );
            }
        }
    }
}

#[test]
fn lod_parameters_match_the_general_path() {
    for lod in [
        (1, 0.0, -1000.0, 1000.0),
        (0, 1.3, -1000.0, 1000.0),
        (0, -0.7, 0.25, 2.5),
        (2, 0.4, -1.0, 1.75),
    ] {
        for min in [GL_NEAREST_MIPMAP_NEAREST, GL_LINEAR_MIPMAP_LINEAR] {
            let c = Case {
                internal: GL_RGBA,
                min,
                mag: GL_LINEAR,
                wrap: [GL_CLAMP_TO_EDGE, GL_REPEAT],
                env: GL_MODULATE,
                tall: true,
                flat: false,
                lod,
            };
            check(&c, &format!("lod {lod:?} min {min:#x}"));
        }
    }
}
