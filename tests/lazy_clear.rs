//! A whole-tile glClear is only recorded in the tile (`framebuffer::Pending`)
//! and stored when something first touches the tile's pixels. Every reader
//! and writer of the buffers must see the cleared values: each test first
//! draws over the whole window (so that the tiles' memory holds other
//! values), then clears, then goes through one access path. The
//! framebuffer is 150 × 100 with 16-pixel tiles (partial tiles at the
//! right and top edges) on 3 threads, unless said otherwise.

use softgl::gl::*;
use softgl::*;

const W: i32 = 150;
const H: i32 = 100;
const N: usize = (W * H) as usize;
/// The clear colour [255, 0, 255, 0] and its packed word.
const CLEAR: [u8; 4] = [255, 0, 255, 0];

fn gl_with(threads: usize, tile: u32) -> Context {
    let mut gl = Context::builder(W as u32, H as u32)
        .depth_bits(24)
        .stencil_bits(8)
        .accum_bits(16)
        .threads(threads)
        .tile_size(tile)
        .build()
        .unwrap();
    // Rows of 150 stencil bytes, and 1-byte bitmap rows, unpadded.
    gl.pixel_store(GL_PACK_ALIGNMENT, 1.0).unwrap();
    gl.pixel_store(GL_UNPACK_ALIGNMENT, 1.0).unwrap();
    gl
}

fn ctx() -> Context {
    gl_with(3, 16)
}

/// Fills the window with colour (0.2, 0.4, 0.6, 0.8) at depth 0.5 and
/// stencil 0x5A, then sets the clear values: colour `CLEAR`, depth 1,
/// stencil 0x3C.
fn dirty(gl: &mut Context) {
    gl.clear_depth(1.0).unwrap();
    gl.clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT)
        .unwrap();
    gl.enable(Cap::DepthTest).unwrap();
    gl.enable(Cap::StencilTest).unwrap();
    gl.stencil_func(CompareFunc::Always, 0x5A, 0xFF).unwrap();
    gl.stencil_op(GL_REPLACE, GL_REPLACE, GL_REPLACE).unwrap();
    gl.color(0.2, 0.4, 0.6, 0.8);
    gl.rect(-1.0, -1.0, 1.0, 1.0).unwrap();
    gl.disable(Cap::StencilTest).unwrap();
    gl.disable(Cap::DepthTest).unwrap();
    gl.clear_color(1.0, 0.0, 1.0, 0.0);
    gl.clear_depth(1.0).unwrap();
    gl.clear_stencil(0x3C).unwrap();
}

/// The drawn colour of `dirty`, as stored.
fn drawn() -> [u8; 4] {
    let mut gl = gl_with(1, 64);
    dirty(&mut gl);
    pixel(&mut gl, 0, 0)
}

fn clear_all(gl: &mut Context) {
    gl.clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT)
        .unwrap();
}

fn pixel(gl: &mut Context, x: i32, y: i32) -> [u8; 4] {
    let mut p = [0u8; 4];
    gl.read_pixels(
        x,
        y,
        1,
        1,
        PixelFormat::Rgba,
        PixelType::UnsignedByte,
        &mut p,
    )
    .unwrap();
    p
}

fn read_rgba(gl: &mut Context) -> Vec<[u8; 4]> {
    let mut out = vec![0u8; N * 4];
    gl.read_pixels(
        0,
        0,
        W,
        H,
        PixelFormat::Rgba,
        PixelType::UnsignedByte,
        &mut out,
    )
    .unwrap();
    out.chunks_exact(4)
        .map(|c| [c[0], c[1], c[2], c[3]])
        .collect()
}

fn read_stencil(gl: &mut Context) -> Vec<u8> {
    let mut out = vec![0u8; N];
    gl.read_pixels(
        0,
        0,
        W,
        H,
        PixelFormat::StencilIndex,
        PixelType::UnsignedByte,
        &mut out,
    )
    .unwrap();
    out
}

fn read_depth(gl: &mut Context) -> Vec<u32> {
    let mut out = vec![0u8; N * 4];
    gl.read_pixels(
        0,
        0,
        W,
        H,
        PixelFormat::DepthComponent,
        PixelType::UnsignedInt,
        &mut out,
    )
    .unwrap();
    out.chunks_exact(4)
        .map(|c| u32::from_ne_bytes([c[0], c[1], c[2], c[3]]))
        .collect()
}

fn all_eq<T: PartialEq + std::fmt::Debug>(v: &[T], want: T, what: &str) {
    if let Some(i) = v.iter().position(|p| *p != want) {
        panic!("{what}: pixel {i} is {:?}, want {want:?}", v[i]);
    }
}

#[test]
fn read_pixels_sees_the_clear() {
    let mut gl = ctx();
    dirty(&mut gl);
    assert_ne!(drawn(), CLEAR);
    clear_all(&mut gl);
    all_eq(&read_rgba(&mut gl), CLEAR, "colour");
    all_eq(
        &read_depth(&mut gl),
        u32::MAX,
        "depth (1.0 as an unsigned int)",
    );
    all_eq(&read_stencil(&mut gl), 0x3C, "stencil");
    assert_eq!(gl.get_error(), None);
}

#[test]
fn image_depth_buffer_and_copy_out_see_the_clear() {
    for (threads, tile) in [(1, 16), (3, 16), (2, 64), (1, 256)] {
        let mut gl = gl_with(threads, tile);
        dirty(&mut gl);
        clear_all(&mut gl);
        let img = gl.read_image().into_raw();
        all_eq(
            &img.chunks_exact(4).collect::<Vec<_>>(),
            &CLEAR[..],
            "read_image",
        );
        all_eq(&gl.depth_buffer(), 0xFF_FFFF, "depth_buffer");
        // The caller's buffer, written by the workers (rows at least as
        // wide as the image) and by the short-row path; it starts with
        // other bytes everywhere.
        for (fmt, px) in [
            (BufferFormat::Rgba, vec![255, 0, 255, 0]),
            (BufferFormat::Bgra, vec![255, 0, 255, 0]),
            (BufferFormat::Argb, vec![0, 255, 0, 255]),
            (BufferFormat::Rgb, vec![255, 0, 255]),
            (BufferFormat::Bgr, vec![255, 0, 255]),
            (BufferFormat::Rgb565, 0xF81Fu16.to_ne_bytes().to_vec()),
        ] {
            for (row_pixels, y_up) in [(W as usize, true), (W as usize + 7, false), (100, true)] {
                // Pending again: the read above stored the clear.
                clear_all(&mut gl);
                let bpp = px.len();
                let mut dst = vec![0x77u8; row_pixels * H as usize * bpp];
                gl.copy_color_out(&mut dst, fmt, row_pixels, y_up);
                for (r, row) in dst.chunks_exact(row_pixels * bpp).enumerate() {
                    // Rows shorter than the image overlap the next; spans
                    // past the buffer's end are left out (the last row's
                    // right part is unwritten).
                    let shown = match row_pixels < W as usize {
                        true if r == H as usize - 1 => 1,
                        _ => (W as usize).min(row_pixels),
                    };
                    for (k, p) in row.chunks_exact(bpp).enumerate().take(shown) {
                        assert_eq!(
                            p,
                            &px[..],
                            "{fmt:?} rows of {row_pixels}: row {r} pixel {k}"
                        );
                    }
                    for (k, p) in row.chunks_exact(bpp).enumerate().skip(W as usize) {
                        assert_eq!(
                            p,
                            &[0x77; 4][..bpp],
                            "{fmt:?}: row {r} pixel {k} is padding"
                        );
                    }
                }
            }
        }
    }
}

#[test]
fn copy_out_then_drawing_then_copy_out() {
    // Tiles left pending by the first frame are drawn on in the second:
    // the clear must be stored under the new drawing.
    let mut gl = ctx();
    dirty(&mut gl);
    let d = drawn();
    let mut dst = vec![0u8; N * 4];
    for frame in 0..3 {
        clear_all(&mut gl);
        if frame > 0 {
            gl.color(0.2, 0.4, 0.6, 0.8);
            gl.rect(-1.0, -1.0, 0.0, 0.0).unwrap();
        }
        gl.copy_color_out(&mut dst, BufferFormat::Rgba, W as usize, true);
        for y in 0..H as usize {
            for x in 0..W as usize {
                let drawn_here = frame > 0 && x < W as usize / 2 && y < H as usize / 2;
                let want = if drawn_here { d } else { CLEAR };
                let o = (y * W as usize + x) * 4;
                assert_eq!(dst[o..o + 4], want, "frame {frame} at ({x}, {y})");
            }
        }
    }
}

#[test]
fn drawing_tests_against_the_cleared_depth_and_stencil() {
    let mut gl = ctx();
    dirty(&mut gl);
    // Depth cleared to 0: nothing at depth 0.5 passes LESS (the memory,
    // 0.5, would not pass either: draw at 0.25 so that it would).
    gl.clear_depth(0.0).unwrap();
    clear_all(&mut gl);
    gl.enable(Cap::DepthTest).unwrap();
    gl.color(0.0, 1.0, 0.0, 1.0);
    gl.rect(-1.0, -1.0, 1.0, 1.0).unwrap(); // triangles at z = 0.5
    gl.begin(Primitive::Lines).unwrap();
    gl.vertex(-1.0, 0.1, -0.5, 1.0);
    gl.vertex(1.0, 0.1, -0.5, 1.0);
    gl.end().unwrap();
    gl.point_size(9.0).unwrap();
    gl.begin(Primitive::Points).unwrap();
    gl.vertex(0.3, 0.3, -0.5, 1.0);
    gl.end().unwrap();
    all_eq(&read_rgba(&mut gl), CLEAR, "nothing passes depth 0");
    // The stencil test against the cleared 0x3C (the memory holds 0x5A).
    gl.disable(Cap::DepthTest).unwrap();
    clear_all(&mut gl);
    gl.enable(Cap::StencilTest).unwrap();
    gl.stencil_func(CompareFunc::Equal, 0x3C, 0xFF).unwrap();
    gl.stencil_op(GL_KEEP, GL_KEEP, GL_KEEP).unwrap();
    gl.rect(-1.0, -1.0, 1.0, 1.0).unwrap();
    all_eq(
        &read_rgba(&mut gl),
        [0, 255, 0, 255],
        "everything passes stencil 0x3C",
    );
}

#[test]
fn masked_and_scissored_clears() {
    // The expected values are worked out by hand: (new & mask) | (old & !mask).
    let mut gl = ctx();
    dirty(&mut gl);
    let d = drawn();
    // A colour-masked clear of a tile whose memory is current (drawn):
    // only red and blue change.
    gl.color_mask(true, false, true, false).unwrap();
    gl.clear(GL_COLOR_BUFFER_BIT).unwrap();
    let rb = [CLEAR[0], d[1], CLEAR[2], d[3]];
    all_eq(&read_rgba(&mut gl), rb, "masked clear of drawn pixels");
    // A masked clear of a pending clear: the masked mix of two clears.
    gl.color_mask(true, true, true, true).unwrap();
    gl.clear_color(0.0, 1.0, 0.0, 1.0);
    gl.clear(GL_COLOR_BUFFER_BIT).unwrap();
    gl.color_mask(false, false, true, true).unwrap();
    gl.clear_color(1.0, 0.0, 1.0, 0.0);
    gl.clear(GL_COLOR_BUFFER_BIT).unwrap();
    gl.color_mask(true, true, true, true).unwrap();
    all_eq(
        &read_rgba(&mut gl),
        [0, 255, 255, 0],
        "masked clear of a pending clear",
    );
    // Stencil write masks, on a pending and on a stored stencil.
    gl.clear_stencil(0xF0).unwrap();
    gl.clear(GL_STENCIL_BUFFER_BIT).unwrap();
    gl.stencil_mask(0x0F).unwrap();
    gl.clear_stencil(0x3C).unwrap();
    gl.clear(GL_STENCIL_BUFFER_BIT).unwrap();
    all_eq(
        &read_stencil(&mut gl),
        0xFC,
        "masked stencil clear of a pending clear",
    );
    gl.clear_stencil(0x01).unwrap();
    gl.clear(GL_STENCIL_BUFFER_BIT).unwrap();
    all_eq(
        &read_stencil(&mut gl),
        0xF1,
        "masked stencil clear of stored pixels",
    );
    gl.stencil_mask(0xFF).unwrap();
    // A depth clear with the depth mask off changes nothing.
    gl.clear_depth(0.0).unwrap();
    gl.clear(GL_DEPTH_BUFFER_BIT).unwrap();
    gl.depth_mask(false).unwrap();
    gl.clear_depth(1.0).unwrap();
    gl.clear(GL_DEPTH_BUFFER_BIT).unwrap();
    gl.depth_mask(true).unwrap();
    all_eq(&read_depth(&mut gl), 0, "depth-masked clear");
    // A scissored clear covering some tiles whole and some in part, over
    // a pending clear and over drawn pixels.
    gl.clear_color(1.0, 0.0, 1.0, 0.0);
    clear_all(&mut gl);
    gl.color(0.2, 0.4, 0.6, 0.8);
    gl.rect(-1.0, -1.0, 0.0, 1.0).unwrap(); // the left half drawn
    gl.enable(Cap::ScissorTest).unwrap();
    gl.scissor(5, 7, 120, 60).unwrap();
    gl.clear_color(0.0, 0.0, 1.0, 1.0);
    gl.clear(GL_COLOR_BUFFER_BIT).unwrap();
    gl.disable(Cap::ScissorTest).unwrap();
    let px = read_rgba(&mut gl);
    for y in 0..H {
        for x in 0..W {
            let want = if (5..125).contains(&x) && (7..67).contains(&y) {
                [0, 0, 255, 255]
            } else if x < W / 2 {
                d
            } else {
                CLEAR
            };
            assert_eq!(
                px[(y * W + x) as usize],
                want,
                "scissored clear at ({x}, {y})"
            );
        }
    }
}

#[test]
fn pixel_rectangles_see_the_clear() {
    let d = drawn();
    // glDrawPixels, depth-tested against the cleared depth 1 (the memory's
    // 0.5 would fail it at 0.8) and blended with the cleared colour.
    let mut gl = ctx();
    dirty(&mut gl);
    clear_all(&mut gl);
    gl.enable(Cap::DepthTest).unwrap();
    gl.enable(Cap::Blend).unwrap();
    gl.blend_func(BlendFactor::One, BlendFactor::One).unwrap();
    gl.window_pos(20.0, 30.0, 0.8).unwrap();
    let img = [0u8, 10, 0, 20].repeat(40 * 50);
    gl.draw_pixels(40, 50, PixelFormat::Rgba, PixelType::UnsignedByte, &img)
        .unwrap();
    gl.disable(Cap::Blend).unwrap();
    gl.disable(Cap::DepthTest).unwrap();
    let px = read_rgba(&mut gl);
    for y in 0..H {
        for x in 0..W {
            let inside = (20..60).contains(&x) && (30..80).contains(&y);
            let want = if inside { [255, 10, 255, 20] } else { CLEAR };
            assert_eq!(px[(y * W + x) as usize], want, "draw_pixels at ({x}, {y})");
        }
    }
    // glCopyPixels from a cleared region onto drawn pixels.
    let mut gl = ctx();
    dirty(&mut gl);
    gl.enable(Cap::ScissorTest).unwrap();
    gl.scissor(0, 0, 64, 48).unwrap();
    clear_all(&mut gl); // bottom-left 64 × 48 cleared (whole 16-tiles)
    gl.disable(Cap::ScissorTest).unwrap();
    gl.window_pos(70.0, 50.0, 0.0).unwrap();
    gl.copy_pixels(0, 0, 64, 48, GL_COLOR).unwrap();
    let px = read_rgba(&mut gl);
    for y in 0..H {
        for x in 0..W {
            let cleared = (x < 64 && y < 48) || ((70..134).contains(&x) && (50..98).contains(&y));
            let want = if cleared { CLEAR } else { d };
            assert_eq!(px[(y * W + x) as usize], want, "copy_pixels at ({x}, {y})");
        }
    }
    // glBitmap writes some pixels of a cleared tile; the others keep
    // the clear.
    let mut gl = ctx();
    dirty(&mut gl);
    clear_all(&mut gl);
    gl.color(0.0, 1.0, 0.0, 1.0);
    gl.window_pos(3.0, 3.0, 0.0).unwrap();
    let bits = [0b1000_0000u8; 4]; // 8 × 4, the left column set
    gl.bitmap(8, 4, 0.0, 0.0, 0.0, 0.0, Some(&bits)).unwrap();
    let px = read_rgba(&mut gl);
    for y in 0..H {
        for x in 0..W {
            let want = if x == 3 && (3..7).contains(&y) {
                [0, 255, 0, 255]
            } else {
                CLEAR
            };
            assert_eq!(px[(y * W + x) as usize], want, "bitmap at ({x}, {y})");
        }
    }
}

#[test]
fn accum_copy_tex_image_and_copy_in_see_the_clear() {
    let mut gl = ctx();
    dirty(&mut gl);
    clear_all(&mut gl);
    // glAccum(LOAD) of the cleared colour, another clear, RETURN.
    gl.accum(AccumOp::Load, 1.0).unwrap();
    gl.clear_color(0.0, 1.0, 0.0, 1.0);
    gl.clear(GL_COLOR_BUFFER_BIT).unwrap();
    gl.accum(AccumOp::Return, 1.0).unwrap();
    all_eq(&read_rgba(&mut gl), CLEAR, "accum load / return");
    // glCopyTexImage2D of a pending clear.
    gl.clear(GL_COLOR_BUFFER_BIT).unwrap();
    gl.bind_texture(TexTarget::T2D, 1).unwrap();
    let t = ImageTarget::Tex(TexTarget::T2D, 0);
    gl.copy_tex_image(t, 0, GL_RGBA as i32, 10, 20, 64, 32, 0)
        .unwrap();
    let mut tex = vec![0u8; 64 * 32 * 4];
    gl.get_tex_image(t, 0, PixelFormat::Rgba, PixelType::UnsignedByte, &mut tex)
        .unwrap();
    all_eq(
        &tex.chunks_exact(4).collect::<Vec<_>>(),
        &[0, 255, 0, 255][..],
        "copy_tex_image",
    );
    // Loading the colour buffer over a pending clear replaces it.
    gl.clear(GL_COLOR_BUFFER_BIT).unwrap();
    let src = [9u8, 8, 7, 6].repeat(N);
    gl.copy_color_in(&src, BufferFormat::Rgba, W as usize, true);
    all_eq(&read_rgba(&mut gl), [9, 8, 7, 6], "copy_color_in");
    assert_eq!(gl.get_error(), None);
}

/// Clears of every kind between draws, and the buffers read back: the
/// same in every thread count and tile size.
#[test]
fn clears_are_invariant() {
    let frame = |threads: usize, tile: u32| {
        let mut gl = gl_with(threads, tile);
        dirty(&mut gl);
        let mut out = Vec::new();
        gl.enable(Cap::DepthTest).unwrap();
        for k in 0..4 {
            let f = k as f32;
            gl.clear_color(0.1 * f, 0.5, 0.9 - 0.2 * f, 1.0);
            gl.clear_depth(0.3 + 0.2 * f as f64).unwrap();
            gl.color_mask(k != 2, true, true, k != 1).unwrap();
            if k == 3 {
                gl.enable(Cap::ScissorTest).unwrap();
                gl.scissor(17, 9, 90, 70).unwrap();
            }
            clear_all(&mut gl);
            gl.disable(Cap::ScissorTest).unwrap();
            gl.color_mask(true, true, true, true).unwrap();
            gl.color(0.3, 0.6 - 0.1 * f, 0.2 * f, 1.0);
            gl.begin(Primitive::Triangles).unwrap();
            gl.vertex(-0.9 + 0.1 * f, -0.8, -0.7, 1.0);
            gl.vertex(0.8, -0.3 + 0.2 * f, 0.6, 1.0);
            gl.vertex(-0.2, 0.9, 0.1, 1.0);
            gl.end().unwrap();
            if k % 2 == 0 {
                let mut dst = vec![0u8; N * 4];
                gl.copy_color_out(&mut dst, BufferFormat::Rgba, W as usize, true);
                out.push(dst);
            }
        }
        out.push(gl.read_image().into_raw());
        out.push(
            gl.depth_buffer()
                .iter()
                .flat_map(|v| v.to_le_bytes())
                .collect(),
        );
        out.push(read_stencil(&mut gl));
        out
    };
    let base = frame(1, 64);
    for (threads, tile) in [(1, 8), (2, 16), (3, 64), (8, 256), (2, 32)] {
        assert!(
            frame(threads, tile) == base,
            "{threads} threads, {tile}-pixel tiles"
        );
    }
}
