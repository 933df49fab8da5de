//! Renders softgl's showcase scene with the Rust API and saves it as a PNG:
//! interpenetrating smooth-shaded cubes under perspective with depth test,
//! a fan of thin triangles, lines and points.
//!
//!     cargo run --release --example showcase [out.png]

use softgl::gl::*;
use softgl::{Cap, Context, MatrixMode, Primitive, ShadeModel};

fn cube(gl: &mut Context, colors: &[[f32; 3]; 6]) {
    // Six faces as quads, counter-clockwise seen from outside.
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
    for (face, c) in F.iter().zip(colors) {
        for (k, v) in face.iter().enumerate() {
            let s = 0.55 + 0.15 * k as f32;
            gl.color(c[0] * s, c[1] * s, c[2] * s, 1.0);
            gl.vertex(v[0], v[1], v[2], 1.0);
        }
    }
    gl.end().unwrap();
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let out = std::env::args()
        .nth(1)
        .unwrap_or_else(|| "target/showcase.png".into());
    let (w, h) = (640u32, 480u32);
    let mut gl = Context::builder(w, h).depth_bits(24).build()?;
    gl.clear_color(0.08, 0.09, 0.12, 1.0);
    gl.clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)?;
    gl.enable(Cap::DepthTest)?;

    gl.matrix_mode(MatrixMode::Projection)?;
    gl.load_identity()?;
    gl.frustum(-0.8, 0.8, -0.6, 0.6, 1.5, 20.0)?;
    gl.matrix_mode(MatrixMode::Modelview)?;

    let palette = [
        [1.0, 0.3, 0.2],
        [0.2, 0.8, 0.3],
        [0.2, 0.4, 1.0],
        [1.0, 0.8, 0.2],
        [0.8, 0.3, 0.9],
        [0.3, 0.9, 0.9],
    ];
    for (i, (x, angle)) in [(-1.2f32, 25.0f32), (1.0, -35.0)].iter().enumerate() {
        gl.load_identity()?;
        gl.translate(*x, 0.0, -6.0 - i as f32)?;
        gl.rotate(*angle, 0.4, 1.0, 0.2)?;
        gl.rotate(20.0, 1.0, 0.0, 0.0)?;
        cube(&mut gl, &palette);
    }

    // A fan of thin triangles in the corner, flat-shaded.
    gl.load_identity()?;
    gl.translate(2.4, 1.6, -5.0)?;
    gl.shade_model(ShadeModel::Flat)?;
    gl.begin(Primitive::TriangleFan)?;
    gl.vertex(0.0, 0.0, 0.0, 1.0);
    for k in 0..=48 {
        let a = k as f32 / 48.0 * std::f32::consts::TAU;
        gl.color(0.5 + 0.5 * a.cos(), 0.5 + 0.5 * (a * 2.0).sin(), 0.6, 1.0);
        gl.vertex(0.7 * a.cos(), 0.7 * a.sin(), 0.0, 1.0);
    }
    gl.end()?;
    gl.shade_model(ShadeModel::Smooth)?;

    // A line strip and points along the bottom.
    gl.load_identity()?;
    gl.translate(0.0, -1.9, -5.0)?;
    gl.begin(Primitive::LineStrip)?;
    for k in 0..=64 {
        let x = -3.0 + 6.0 * k as f32 / 64.0;
        gl.color(1.0, k as f32 / 64.0, 0.2, 1.0);
        gl.vertex(x, 0.25 * (x * 3.0).sin(), 0.0, 1.0);
    }
    gl.end()?;
    gl.begin(Primitive::Points)?;
    gl.color(1.0, 1.0, 1.0, 1.0);
    for k in 0..=32 {
        gl.vertex(-3.0 + 6.0 * k as f32 / 32.0, 0.4, 0.0, 1.0);
    }
    gl.end()?;

    gl.finish()?;
    gl.save_png(&out)?;
    println!("wrote {out} ({w}×{h}, {} rasterizer threads)", gl.threads());
    Ok(())
}
