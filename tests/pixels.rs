//! Raster position, pixel rectangles, bitmaps and the accumulation buffer
//! through the Rust API (GL 1.5 §2.13, §3.6–3.7, §4.2.4, §4.3): errors
//! leave state and pixels unchanged, and exact results.

mod common;

use common::{assert_same_state, px, snapshot};
use softgl::gl::*;
use softgl::*;

fn gl(w: u32, h: u32) -> Context {
    Context::builder(w, h)
        .accum_bits(16)
        .threads(1)
        .build()
        .unwrap()
}

#[test]
fn erroring_commands_change_nothing() {
    let mut c = gl(16, 16);
    c.window_pos(3.0, 4.0, 0.0).unwrap();
    let before = snapshot(&c);
    let img = c.read_image();
    let px4 = [255u8; 4];
    let fmt = PixelFormat::Rgba;
    let ub = PixelType::UnsignedByte;
    assert_eq!(
        c.draw_pixels(-1, 1, fmt, ub, &px4),
        Err(Error::InvalidValue)
    );
    assert_eq!(
        c.draw_pixels(2, 2, fmt, ub, &px4),
        Err(Error::InvalidOperation),
        "data shorter than the image"
    );
    assert_eq!(
        c.draw_pixels(1, 1, PixelFormat::Rgb, PixelType::UnsignedShort4444, &px4),
        Err(Error::InvalidOperation)
    );
    assert_eq!(c.copy_pixels(0, 0, 1, 1, GL_RGBA), Err(Error::InvalidEnum));
    assert_eq!(
        c.copy_pixels(0, 0, -1, 1, GL_COLOR),
        Err(Error::InvalidValue)
    );
    assert_eq!(
        c.bitmap(-1, 1, 0.0, 0.0, 1.0, 1.0, None),
        Err(Error::InvalidValue)
    );
    assert_eq!(c.draw_buffer(GL_AUX1), Err(Error::InvalidOperation));
    assert_eq!(c.read_buffer(GL_BACK_RIGHT), Err(Error::InvalidOperation));
    assert_eq!(c.draw_buffer(GL_TEXTURE_2D), Err(Error::InvalidEnum));
    assert_eq!(AccumOp::try_from(GL_TEXTURE_2D), Err(Error::InvalidEnum));
    c.begin(Primitive::Points).unwrap();
    assert_eq!(
        c.raster_pos(0.0, 0.0, 0.0, 1.0),
        Err(Error::InvalidOperation)
    );
    assert_eq!(c.window_pos(0.0, 0.0, 0.0), Err(Error::InvalidOperation));
    assert_eq!(c.pixel_zoom(2.0, 2.0), Err(Error::InvalidOperation));
    assert_eq!(c.accum(AccumOp::Load, 1.0), Err(Error::InvalidOperation));
    assert_eq!(
        c.clear_accum(1.0, 1.0, 1.0, 1.0),
        Err(Error::InvalidOperation)
    );
    assert_eq!(
        c.draw_pixels(1, 1, fmt, ub, &px4),
        Err(Error::InvalidOperation)
    );
    c.end().unwrap();
    assert_same_state(&before, &snapshot(&c), "after errors");
    assert_eq!(c.read_image(), img, "pixels changed by an erroring command");
    assert_eq!(
        c.get_floats(GL_CURRENT_RASTER_POSITION).unwrap(),
        [3.0, 4.0, 0.0, 1.0]
    );

    let mut none = Context::builder(8, 8).build().unwrap();
    assert_eq!(none.accum(AccumOp::Add, 0.5), Err(Error::InvalidOperation));
    assert_eq!(none.get_integers(GL_ACCUM_RED_BITS).unwrap(), [0]);
    assert_eq!(c.get_integers(GL_ACCUM_ALPHA_BITS).unwrap(), [16]);
}

#[test]
fn draw_pixels_zoom_and_depth_test() {
    let mut c = gl(32, 32);
    c.clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT).unwrap();
    // A 2×1 image, zoom 3 × 2 at (4, 5): columns 4..7 and 7..10, rows 5, 6.
    let img = [255, 0, 0, 255, 0, 255, 0, 255];
    c.pixel_zoom(3.0, 2.0).unwrap();
    c.window_pos(4.0, 5.0, 0.5).unwrap();
    c.enable(Cap::DepthTest).unwrap();
    c.draw_pixels(2, 1, PixelFormat::Rgba, PixelType::UnsignedByte, &img)
        .unwrap();
    let out = c.read_image();
    for y in 5..7 {
        for x in 4..7 {
            assert_eq!(px(&out, x, y), [255, 0, 0, 255], "({x},{y})");
        }
        for x in 7..10 {
            assert_eq!(px(&out, x, y), [0, 255, 0, 255], "({x},{y})");
        }
        assert_eq!(px(&out, 10, y), [0, 0, 0, 0]);
        assert_eq!(px(&out, 3, y), [0, 0, 0, 0]);
    }
    assert_eq!(px(&out, 5, 7), [0, 0, 0, 0]);
    // The fragments wrote depth 0.5: a second draw at 0.75 fails GL_LESS.
    let blue = [0, 0, 255, 255, 0, 0, 255, 255];
    c.window_pos(4.0, 5.0, 0.75).unwrap();
    c.draw_pixels(2, 1, PixelFormat::Rgba, PixelType::UnsignedByte, &blue)
        .unwrap();
    assert_eq!(px(&c.read_image(), 5, 5), [255, 0, 0, 255]);
    c.window_pos(4.0, 5.0, 0.25).unwrap();
    c.draw_pixels(2, 1, PixelFormat::Rgba, PixelType::UnsignedByte, &blue)
        .unwrap();
    assert_eq!(px(&c.read_image(), 5, 5), [0, 0, 255, 255]);
}

#[test]
fn copy_pixels_depth_and_stencil_through_transfer() {
    let mut c = gl(16, 16);
    c.clear_depth(0.5).unwrap();
    c.clear_stencil(3).unwrap();
    c.clear(GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT)
        .unwrap();
    c.enable(Cap::DepthTest).unwrap();
    c.depth_func(CompareFunc::Always).unwrap();
    c.pixel_transfer(GL_DEPTH_SCALE, 0.5).unwrap();
    c.pixel_transfer(GL_INDEX_SHIFT, 2.0).unwrap();
    c.window_pos(8.0, 8.0, 0.0).unwrap();
    c.copy_pixels(0, 0, 2, 2, GL_DEPTH).unwrap();
    c.copy_pixels(0, 0, 2, 2, GL_STENCIL).unwrap();
    c.pixel_transfer(GL_DEPTH_SCALE, 1.0).unwrap();
    c.pixel_transfer(GL_INDEX_SHIFT, 0.0).unwrap();
    let mut z = [0u8; 4];
    c.read_pixels(
        9,
        9,
        1,
        1,
        PixelFormat::DepthComponent,
        PixelType::UnsignedInt,
        &mut z,
    )
    .unwrap();
    let z = u32::from_ne_bytes(z) >> 8;
    assert!(z.abs_diff(4_194_304) <= 1, "depth 0.25 copied, got {z}");
    let mut s = [0u8; 1];
    c.read_pixels(
        9,
        9,
        1,
        1,
        PixelFormat::StencilIndex,
        PixelType::UnsignedByte,
        &mut s,
    )
    .unwrap();
    assert_eq!(s[0], 12, "stencil 3 << 2");
}

#[test]
fn accumulation_honours_scissor_and_mask() {
    let mut c = gl(8, 8);
    c.clear_accum(1.0, 0.5, 0.0, 1.0).unwrap();
    c.clear(GL_ACCUM_BUFFER_BIT).unwrap();
    c.enable(Cap::ScissorTest).unwrap();
    c.scissor(0, 0, 4, 8).unwrap();
    c.clear_accum(0.0, 0.0, 0.0, 0.0).unwrap();
    c.clear(GL_ACCUM_BUFFER_BIT).unwrap();
    c.disable(Cap::ScissorTest).unwrap();
    c.clear_color(0.0, 0.0, 1.0, 0.0);
    c.clear(GL_COLOR_BUFFER_BIT).unwrap();
    c.color_mask(true, true, false, true).unwrap();
    c.accum(AccumOp::Return, 1.0).unwrap();
    let out = c.read_image();
    assert_eq!(
        px(&out, 1, 1),
        [0, 0, 255, 0],
        "cleared to 0 under the scissor"
    );
    assert_eq!(px(&out, 6, 1), [255, 127, 255, 255], "blue masked");
    c.resize(4, 4).unwrap();
    c.accum(AccumOp::Return, 1.0).unwrap();
    assert_eq!(
        px(&c.read_image(), 1, 1),
        [0, 0, 0, 0],
        "resized buffer is zero"
    );
}

#[test]
fn pixel_commands_record_into_display_lists() {
    let mut c = gl(16, 16);
    let img = [10u8, 20, 30, 255, 40, 50, 60, 255];
    c.new_list(1, ListMode::Compile).unwrap();
    c.window_pos(2.0, 3.0, 0.0).unwrap();
    // The image is captured with the unpack store of compile time.
    c.draw_pixels(2, 1, PixelFormat::Rgba, PixelType::UnsignedByte, &img)
        .unwrap();
    c.pixel_zoom(2.0, 2.0).unwrap();
    c.end_list().unwrap();
    assert_eq!(
        c.get_floats(GL_CURRENT_RASTER_POSITION).unwrap(),
        [0.0, 0.0, 0.0, 1.0],
        "GL_COMPILE does not execute"
    );
    assert_eq!(px(&c.read_image(), 2, 3), [0, 0, 0, 0]);
    c.pixel_store(GL_UNPACK_SKIP_PIXELS, 1.0).unwrap();
    c.call_list(1).unwrap();
    c.pixel_store(GL_UNPACK_SKIP_PIXELS, 0.0).unwrap();
    let out = c.read_image();
    assert_eq!(px(&out, 2, 3), [10, 20, 30, 255]);
    assert_eq!(px(&out, 3, 3), [40, 50, 60, 255]);
    assert_eq!(c.get_floats(GL_ZOOM_X).unwrap(), [2.0]);
}

#[test]
fn push_pop_attrib_restores_the_pixel_rectangle_state() {
    let mut c = gl(8, 8);
    c.window_pos(1.0, 2.0, 0.0).unwrap();
    c.clear_accum(0.5, 0.5, 0.5, 0.5).unwrap();
    c.push_attrib(GL_CURRENT_BIT | GL_PIXEL_MODE_BIT | GL_COLOR_BUFFER_BIT | GL_ACCUM_BUFFER_BIT)
        .unwrap();
    c.raster_pos(5.0, 0.0, 0.0, 1.0).unwrap(); // invalid
    c.pixel_zoom(2.0, -1.0).unwrap();
    c.draw_buffer(GL_NONE).unwrap();
    c.read_buffer(GL_BACK).unwrap();
    c.clear_accum(0.0, 0.0, 0.0, 0.0).unwrap();
    c.pop_attrib().unwrap();
    assert_eq!(
        c.get_floats(GL_CURRENT_RASTER_POSITION).unwrap(),
        [1.0, 2.0, 0.0, 1.0]
    );
    assert_eq!(
        c.get_integers(GL_CURRENT_RASTER_POSITION_VALID).unwrap(),
        [1]
    );
    assert_eq!(c.get_floats(GL_ZOOM_Y).unwrap(), [1.0]);
    assert_eq!(c.get_integers(GL_DRAW_BUFFER).unwrap(), [GL_FRONT as i32]);
    assert_eq!(c.get_integers(GL_READ_BUFFER).unwrap(), [GL_FRONT as i32]);
    assert_eq!(c.get_floats(GL_ACCUM_CLEAR_VALUE).unwrap(), [0.5; 4]);
}

/// A colour buffer without alpha bitplanes (OSMesa's OSMESA_RGB, BGR and
/// RGB_565): GL_ALPHA_BITS is 0, the destination alpha reads 1 in
/// glReadPixels, blending, glCopyPixels, glCopyTexImage and glAccum
/// (GL 1.5 §4.3.2, §4.1.8), whatever was cleared or drawn; as on Mesa's
/// OSMesa with an OSMESA_RGB buffer.
#[test]
fn a_buffer_without_alpha_reads_alpha_one() {
    let mut c = Context::builder(4, 2)
        .alpha_bits(0)
        .accum_bits(16)
        .threads(1)
        .build()
        .unwrap();
    assert_eq!(c.get_integers(GL_ALPHA_BITS).unwrap(), [0]);
    assert_eq!(c.get_integers(GL_RED_BITS).unwrap(), [8]);
    let read = |c: &mut Context, x: i32| {
        let mut p = [0u8; 4];
        c.read_pixels(
            x,
            0,
            1,
            1,
            PixelFormat::Rgba,
            PixelType::UnsignedByte,
            &mut p,
        )
        .unwrap();
        p
    };
    assert_eq!(read(&mut c, 0)[3], 255, "before any clear");
    c.clear_color(0.3, 0.6, 0.9, 0.45);
    c.clear(GL_COLOR_BUFFER_BIT).unwrap();
    assert_eq!(read(&mut c, 0), [76, 153, 230, 255]);
    // DST_ALPHA is 1: the source replaces the destination.
    c.enable(Cap::Blend).unwrap();
    c.blend_func(BlendFactor::DstAlpha, BlendFactor::OneMinusDstAlpha)
        .unwrap();
    c.color(1.0, 0.2, 0.1, 0.7);
    c.begin(Primitive::Triangles).unwrap();
    c.vertex(-1.0, -1.0, 0.0, 1.0);
    c.vertex(3.0, -1.0, 0.0, 1.0);
    c.vertex(-1.0, 3.0, 0.0, 1.0);
    c.end().unwrap();
    c.disable(Cap::Blend).unwrap();
    assert_eq!(read(&mut c, 0), [255, 51, 26, 255]);
    let mut a = [0u8; 1];
    c.read_pixels(
        0,
        0,
        1,
        1,
        PixelFormat::Alpha,
        PixelType::UnsignedByte,
        &mut a,
    )
    .unwrap();
    assert_eq!(a, [255]);
    c.accum(AccumOp::Load, 0.5).unwrap();
    c.accum(AccumOp::Return, 1.0).unwrap();
    assert_eq!(read(&mut c, 0), [127, 25, 13, 255]);
    // Copies carry alpha 1; the colour mask query keeps the caller's mask.
    c.window_pos(1.0, 0.0, 0.0).unwrap();
    c.copy_pixels(0, 0, 1, 1, GL_COLOR).unwrap();
    assert_eq!(read(&mut c, 1), [127, 25, 13, 255]);
    let t2d = ImageTarget::Tex(TexTarget::T2D, 0);
    c.copy_tex_image(t2d, 0, GL_RGBA as i32, 0, 0, 1, 1, 0)
        .unwrap();
    let mut t = [0u8; 4];
    c.get_tex_image(t2d, 0, PixelFormat::Rgba, PixelType::UnsignedByte, &mut t)
        .unwrap();
    assert_eq!(t, [127, 25, 13, 255]);
    assert_eq!(c.get_integers(GL_COLOR_WRITEMASK).unwrap(), [1; 4]);
    // The same after a resize (new buffers).
    c.resize(8, 8).unwrap();
    assert_eq!(read(&mut c, 5)[3], 255);
}

/// OSMesa buffers of 16-bit and float channels (OSMesaMakeCurrent with
/// GL_UNSIGNED_SHORT or GL_FLOAT, which Mesa's OSMesa accepts): the 8-bit
/// image widened exactly (v·257, v/255) in the format's channel order, and
/// read back in (rounded to 8 bits) when a buffer is bound again.
#[test]
fn wide_channel_buffers_receive_the_image_widened() {
    let mut c = gl(2, 1);
    c.clear_color(1.0, 0.2, 0.0, 0.7);
    c.clear(GL_COLOR_BUFFER_BIT).unwrap();
    let mut u16s = vec![0u8; 2 * 4 * 2];
    c.copy_color_out_channels(&mut u16s, BufferFormat::Rgba, BufferChannel::U16, 2, true);
    let v: Vec<u16> = u16s
        .chunks_exact(2)
        .map(|p| u16::from_ne_bytes([p[0], p[1]]))
        .collect();
    assert_eq!(v, [65535, 13107, 0, 178 * 257, 65535, 13107, 0, 178 * 257]);
    let mut f32s = vec![0u8; 2 * 3 * 4];
    c.copy_color_out_channels(&mut f32s, BufferFormat::Bgr, BufferChannel::F32, 2, true);
    let f: Vec<f32> = f32s
        .chunks_exact(4)
        .map(|p| f32::from_ne_bytes([p[0], p[1], p[2], p[3]]))
        .collect();
    assert_eq!(f, [0.0, 0.2, 1.0, 0.0, 0.2, 1.0]);
    // Back in: floats rounded to 8 bits, clamped.
    let src: Vec<u8> = [0.5f32, -1.0, 2.0, 0.25, 0.0, 0.0, 0.0, 1.0]
        .iter()
        .flat_map(|x| x.to_ne_bytes())
        .collect();
    c.copy_color_in_channels(&src, BufferFormat::Rgba, BufferChannel::F32, 2, true);
    let img = c.read_image();
    assert_eq!(px(&img, 0, 0), [128, 0, 255, 64]);
    assert_eq!(px(&img, 1, 0), [0, 0, 0, 255]);
}

/// §2.13 computes the raster colour "just as is done for a vertex", and
/// §2.14.6 clamps a vertex's colours after lighting, enabled or not: an
/// unlit glRasterPos with the current colour (1.5, −0.5, 0.5, 2) reads
/// back (1, 0, 0.5, 1), the colour a point fed back with. (Mesa 22.3's
/// glRasterPos keeps 1.5, −0.5, 0.5, 2 there.)
#[test]
fn raster_colour_is_clamped_like_a_vertex_colour() {
    let mut gl = common::ctx(8, 8);
    gl.color(1.5, -0.5, 0.5, 2.0);
    gl.raster_pos(0.0, 0.0, 0.0, 1.0).unwrap();
    assert_eq!(
        gl.get_floats(GL_CURRENT_RASTER_COLOR).unwrap(),
        [1.0, 0.0, 0.5, 1.0]
    );
}

/// The raster position is lit in eye coordinates like a vertex (§2.13):
/// a positional light at eye (0, 5, −5) above a raster position at eye
/// (0, 0, −5) with normal (0, 1, 0) gives n·L = 1, colour 0.04 + 0.8 =
/// 0.84, what a point there feeds back on Mesa too. (Mesa 22.3's
/// glRasterPos lights with the object coordinates (0, 0, 0) against the
/// eye-space light and reads 0.6057.)
#[test]
fn raster_position_is_lit_in_eye_coordinates() {
    let mut gl = common::ctx(8, 8);
    gl.enable(Cap::Lighting).unwrap();
    gl.enable(Cap::Light(0)).unwrap();
    gl.light(Light(0), LightParam::Position, &[0.0, 5.0, -5.0, 1.0])
        .unwrap();
    gl.matrix_mode(MatrixMode::Projection).unwrap();
    gl.ortho(-1.0, 1.0, -1.0, 1.0, -10.0, 10.0).unwrap();
    gl.matrix_mode(MatrixMode::Modelview).unwrap();
    gl.translate(0.0, 0.0, -5.0).unwrap();
    gl.normal(0.0, 1.0, 0.0);
    gl.raster_pos(0.0, 0.0, 0.0, 1.0).unwrap();
    let c = gl.get_floats(GL_CURRENT_RASTER_COLOR).unwrap();
    for k in 0..3 {
        assert!((c[k] - 0.84).abs() < 1e-6, "{c:?}");
    }
}
