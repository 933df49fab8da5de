//! Scenes in flight (src/raster/pool.rs): a full scene is rasterized by
//! the workers while the caller goes on binning, so every command that
//! reads or writes the buffers, or changes what later drawing sees, must
//! still act in submission order. The same command stream must give the
//! same pixels with one thread and one scene per frame as with several
//! threads and scenes of one or three primitives.

use softgl::gl::*;
use softgl::*;

const W: u32 = 96;
const H: u32 = 64;

/// What one run produced: every read-back along the way and the last image.
#[derive(PartialEq)]
struct Output {
    reads: Vec<Vec<u8>>,
    image: Vec<u8>,
    depth: Vec<u32>,
}

fn texture_4x4(gl: &mut Context, seed: u8) {
    let texels: Vec<u8> = (0..64u8)
        .map(|i| i.wrapping_mul(37).wrapping_add(seed))
        .collect();
    let p = PixelData {
        format: PixelFormat::Rgba,
        ty: PixelType::UnsignedByte,
        data: Some(&texels),
    };
    gl.tex_sub_image(
        ImageTarget::Tex(TexTarget::T2D, 0),
        0,
        [0, 0, 0],
        [4, 4, 1],
        &p,
    )
    .unwrap();
}

fn quad(gl: &mut Context, i: usize) {
    let x = -1.0 + (i % 9) as f32 * 0.2;
    let y = -1.0 + (i % 7) as f32 * 0.25;
    let z = ((i * 13) % 17) as f32 / 17.0 - 0.5;
    gl.begin(Primitive::Quads).unwrap();
    for (k, (dx, dy)) in [(0.0, 0.0), (0.7, 0.1), (0.6, 0.8), (-0.1, 0.6)]
        .into_iter()
        .enumerate()
    {
        gl.color(0.3 + 0.1 * k as f32, 0.9, 0.5, 0.75);
        gl.tex_coord(dx * 1.3, dy * 1.1, 0.0, 1.0);
        gl.vertex(x + dx, y + dy, z, 1.0);
    }
    gl.end().unwrap();
}

fn run(threads: usize, scene_prims: Option<usize>) -> Output {
    let mut b = Context::builder(W, H)
        .depth_bits(24)
        .stencil_bits(8)
        .threads(threads)
        .tile_size(16);
    if let Some(n) = scene_prims {
        b = b.scene_prims(n);
    }
    let mut gl = b.build().unwrap();
    let zeros = vec![0u8; 64];
    let p = PixelData {
        format: PixelFormat::Rgba,
        ty: PixelType::UnsignedByte,
        data: Some(&zeros),
    };
    gl.tex_image(
        ImageTarget::Tex(TexTarget::T2D, 0),
        0,
        GL_RGBA as i32,
        [4, 4, 1],
        0,
        &p,
    )
    .unwrap();
    for (pname, v) in [
        (GL_TEXTURE_MIN_FILTER, GL_NEAREST),
        (GL_TEXTURE_MAG_FILTER, GL_NEAREST),
    ] {
        gl.tex_parameter(TexTarget::T2D, pname, &[v as f32])
            .unwrap();
    }
    gl.clear_color(0.2, 0.1, 0.3, 1.0);
    gl.clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT).unwrap();
    gl.enable(Cap::DepthTest).unwrap();
    gl.enable(Cap::Texture(TexTarget::T2D)).unwrap();
    gl.enable(Cap::Blend).unwrap();
    gl.blend_func(BlendFactor::SrcAlpha, BlendFactor::OneMinusSrcAlpha)
        .unwrap();
    let mut reads = Vec::new();
    for i in 0..60 {
        if i % 5 == 0 {
            // New texels: the quads drawn before keep the old ones.
            texture_4x4(&mut gl, i as u8);
        }
        if i % 7 == 3 {
            // The texture from what is drawn so far.
            gl.copy_tex_sub_image(
                ImageTarget::Tex(TexTarget::T2D, 0),
                0,
                [0, 0, 0],
                (i * 5 % 80) as i32,
                (i * 3 % 50) as i32,
                4,
                4,
            )
            .unwrap();
        }
        if i % 11 == 4 {
            let n = gl.read_pixels_size(W as i32, 2, PixelFormat::Rgba, PixelType::UnsignedByte);
            let mut out = vec![0u8; n];
            gl.read_pixels(
                0,
                (i % 30) as i32,
                W as i32,
                2,
                PixelFormat::Rgba,
                PixelType::UnsignedByte,
                &mut out,
            )
            .unwrap();
            reads.push(out);
        }
        if i % 13 == 6 {
            // A scissored clear between the quads.
            gl.enable(Cap::ScissorTest).unwrap();
            gl.scissor(i as i32, 8, 30, 20).unwrap();
            gl.clear(GL_COLOR_BUFFER_BIT).unwrap();
            gl.disable(Cap::ScissorTest).unwrap();
        }
        quad(&mut gl, i);
    }
    gl.finish().unwrap();
    Output {
        reads,
        image: gl.read_image().into_raw(),
        depth: gl.depth_buffer(),
    }
}

#[test]
fn scenes_in_flight_keep_submission_order() {
    let reference = run(1, None);
    let distinct: std::collections::HashSet<&[u8]> = reference.image.chunks(4).collect();
    assert!(
        distinct.len() > 20,
        "only {} colours: the scene tests nothing",
        distinct.len()
    );
    for (threads, prims) in [(2, Some(1)), (4, Some(3)), (2, None), (3, Some(2))] {
        let out = run(threads, prims);
        assert!(
            out.reads == reference.reads,
            "{threads} threads, scenes of {prims:?}: a read-back differs"
        );
        assert!(
            out.image == reference.image,
            "{threads} threads, scenes of {prims:?}: the image differs"
        );
        assert!(
            out.depth == reference.depth,
            "{threads} threads, scenes of {prims:?}: the depth differs"
        );
    }
}

#[test]
fn contexts_with_workers_drop_cleanly() {
    // Workers start, rasterize, and are joined when the context goes,
    // also with a scene still in flight.
    for _ in 0..50 {
        let mut gl = Context::builder(W, H)
            .threads(2)
            .scene_prims(1)
            .build()
            .unwrap();
        gl.clear(GL_COLOR_BUFFER_BIT).unwrap();
        for i in 0..4 {
            quad(&mut gl, i);
        }
    }
}

/// The expected OSMesa buffer of `img` (rows of `rp` pixels, `rp` ≥ width).
fn expected_out(
    img: &image::RgbaImage,
    fmt: BufferFormat,
    rp: usize,
    y_up: bool,
    len: usize,
) -> Vec<u8> {
    let bpp = fmt.bytes_per_pixel();
    let (w, h) = (img.width() as usize, img.height() as usize);
    let mut out = vec![0xAB; len];
    for row in 0..h {
        let brow = if y_up { h - 1 - row } else { row };
        for x in 0..w {
            let [r, g, b, a] = img.get_pixel(x as u32, row as u32).0;
            let v565 = (((r as u16) >> 3) << 11) | (((g as u16) >> 2) << 5) | ((b as u16) >> 3);
            let px: Vec<u8> = match fmt {
                BufferFormat::Rgba => vec![r, g, b, a],
                BufferFormat::Bgra => vec![b, g, r, a],
                BufferFormat::Argb => vec![a, r, g, b],
                BufferFormat::Rgb => vec![r, g, b],
                BufferFormat::Bgr => vec![b, g, r],
                BufferFormat::Rgb565 => v565.to_ne_bytes().to_vec(),
            };
            let o = (brow * rp + x) * bpp;
            out[o..o + bpp].copy_from_slice(&px);
        }
    }
    out
}

#[test]
fn copy_out_writes_every_tile_in_every_format() {
    let formats = [
        BufferFormat::Rgba,
        BufferFormat::Bgra,
        BufferFormat::Argb,
        BufferFormat::Rgb,
        BufferFormat::Bgr,
        BufferFormat::Rgb565,
    ];
    for threads in [1, 2, 3] {
        for fmt in formats {
            for (extra, y_up) in [(0, true), (0, false), (5, true)] {
                // Edge tiles narrower and shorter than the others.
                let (w, h) = (90, 61);
                let mut gl = Context::builder(w, h)
                    .depth_bits(24)
                    .threads(threads)
                    .tile_size(16)
                    .scene_prims(2)
                    .build()
                    .unwrap();
                gl.clear_color(0.1, 0.5, 0.9, 1.0);
                gl.clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT).unwrap();
                gl.enable(Cap::DepthTest).unwrap();
                for i in 0..9 {
                    quad(&mut gl, i);
                }
                // Scenes are in flight here: the copy must wait for them.
                let rp = w as usize + extra;
                let len = rp * h as usize * fmt.bytes_per_pixel() + 7;
                let mut dst = vec![0xAB; len];
                gl.copy_color_out(&mut dst, fmt, rp, y_up);
                let img = gl.read_image();
                let want = expected_out(&img, fmt, rp, y_up, len);
                assert!(
                    dst == want,
                    "{threads} threads, {fmt:?}, row of {rp} pixels, y_up {y_up}"
                );
            }
        }
    }
}

#[test]
fn copy_out_with_short_rows_is_the_same_on_every_thread_count() {
    // OSMESA_ROW_LENGTH below the width: rows overlap; the later rows win,
    // whatever the thread count.
    let out = |threads: usize| {
        let mut gl = Context::builder(W, H)
            .threads(threads)
            .tile_size(16)
            .build()
            .unwrap();
        for i in 0..9 {
            quad(&mut gl, i);
        }
        let mut dst = vec![0u8; (W as usize - 20) * H as usize * 4 + 80];
        gl.copy_color_out(&mut dst, BufferFormat::Rgba, W as usize - 20, true);
        dst
    };
    assert!(out(1) == out(2));
}
