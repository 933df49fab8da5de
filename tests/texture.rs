//! Texturing through the Rust API: uploads read back exactly through
//! glGetTexImage for several formats and types, draws queued before a
//! texture changes keep the old texels, objects shared by a namespace,
//! and the basic texture functions on a drawn quad.

mod common;

use common::ctx;
use softgl::gl::*;
use softgl::*;

fn quad(gl: &mut Context, x0: f32, x1: f32) {
    gl.begin(Primitive::Quads).unwrap();
    gl.tex_coord(0.0, 0.0, 0.0, 1.0);
    gl.vertex(x0, -1.0, 0.0, 1.0);
    gl.tex_coord(1.0, 0.0, 0.0, 1.0);
    gl.vertex(x1, -1.0, 0.0, 1.0);
    gl.tex_coord(1.0, 1.0, 0.0, 1.0);
    gl.vertex(x1, 1.0, 0.0, 1.0);
    gl.tex_coord(0.0, 1.0, 0.0, 1.0);
    gl.vertex(x0, 1.0, 0.0, 1.0);
    gl.end().unwrap();
}

fn upload(
    gl: &mut Context,
    internal: u32,
    w: i32,
    h: i32,
    f: PixelFormat,
    t: PixelType,
    data: &[u8],
) {
    let p = PixelData {
        format: f,
        ty: t,
        data: Some(data),
    };
    gl.tex_image(
        ImageTarget::Tex(TexTarget::T2D, 0),
        0,
        internal as i32,
        [w, h, 1],
        0,
        &p,
    )
    .unwrap();
}

fn read_back(gl: &mut Context, n: usize) -> Vec<u8> {
    let mut out = vec![0u8; n * 4];
    gl.get_tex_image(
        ImageTarget::Tex(TexTarget::T2D, 0),
        0,
        PixelFormat::Rgba,
        PixelType::UnsignedByte,
        &mut out,
    )
    .unwrap();
    out
}

#[test]
fn uploads_round_trip_through_get_tex_image() {
    let mut gl = ctx(8, 8);
    gl.pixel_store(GL_UNPACK_ALIGNMENT, 1.0).unwrap();
    // RGBA bytes: exact.
    let rgba: Vec<u8> = (0..16u8).map(|i| i * 17).collect();
    upload(
        &mut gl,
        GL_RGBA,
        2,
        2,
        PixelFormat::Rgba,
        PixelType::UnsignedByte,
        &rgba,
    );
    assert_eq!(read_back(&mut gl, 4), rgba);
    // BGRA as UNSIGNED_INT_8_8_8_8_REV: the bytes of a little-endian
    // word are B, G, R, A.
    let words: [u32; 1] = [0x4433_2211];
    let bytes = words[0].to_ne_bytes();
    upload(
        &mut gl,
        GL_RGBA8,
        1,
        1,
        PixelFormat::Bgra,
        PixelType::UnsignedInt8888Rev,
        &bytes,
    );
    assert_eq!(read_back(&mut gl, 1), vec![0x33, 0x22, 0x11, 0x44]);
    // RGB floats (clamped, rne to 8 bits), alpha 1.
    let f: Vec<u8> = [0.5f32, -1.0, 2.0]
        .iter()
        .flat_map(|x| x.to_ne_bytes())
        .collect();
    upload(
        &mut gl,
        GL_RGB,
        1,
        1,
        PixelFormat::Rgb,
        PixelType::Float,
        &f,
    );
    assert_eq!(read_back(&mut gl, 1), vec![128, 0, 255, 255]);
    // LUMINANCE_ALPHA from unsigned shorts: 0xFFFF → 255, 0x8080 → 128.
    let la: Vec<u8> = [0xFFFFu16, 0x8080]
        .iter()
        .flat_map(|x| x.to_ne_bytes())
        .collect();
    upload(
        &mut gl,
        GL_LUMINANCE_ALPHA,
        1,
        1,
        PixelFormat::LuminanceAlpha,
        PixelType::UnsignedShort,
        &la,
    );
    assert_eq!(read_back(&mut gl, 1), vec![255, 0, 0, 128]);
    // 5_6_5: red 31 → 255, green 0, blue 16 → 132 (bit replication).
    let v: u16 = (31 << 11) | 16;
    upload(
        &mut gl,
        GL_RGB,
        1,
        1,
        PixelFormat::Rgb,
        PixelType::UnsignedShort565,
        &v.to_ne_bytes(),
    );
    assert_eq!(read_back(&mut gl, 1), vec![255, 0, 132, 255]);
    // Odd-width RGB rows at alignment 1.
    let rgb: Vec<u8> = (0..9u8).collect();
    upload(
        &mut gl,
        GL_RGB,
        3,
        1,
        PixelFormat::Rgb,
        PixelType::UnsignedByte,
        &rgb,
    );
    assert_eq!(
        read_back(&mut gl, 3),
        vec![0, 1, 2, 255, 3, 4, 5, 255, 6, 7, 8, 255]
    );
}

fn textured_gl() -> Context {
    let mut gl = ctx(16, 8);
    gl.enable(Cap::Texture(TexTarget::T2D)).unwrap();
    gl.tex_parameter(TexTarget::T2D, GL_TEXTURE_MIN_FILTER, &[GL_NEAREST as f32])
        .unwrap();
    gl.tex_parameter(TexTarget::T2D, GL_TEXTURE_MAG_FILTER, &[GL_NEAREST as f32])
        .unwrap();
    gl.tex_env(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, &[GL_REPLACE as f32])
        .unwrap();
    gl
}

#[test]
fn queued_draws_keep_the_texels_they_were_issued_with() {
    let mut gl = textured_gl();
    upload(
        &mut gl,
        GL_RGBA,
        1,
        1,
        PixelFormat::Rgba,
        PixelType::UnsignedByte,
        &[255, 0, 0, 255],
    );
    quad(&mut gl, -1.0, 0.0);
    // Not flushed yet: the left quad is still queued.
    let green = [0u8, 255, 0, 255];
    let p = PixelData {
        format: PixelFormat::Rgba,
        ty: PixelType::UnsignedByte,
        data: Some(&green),
    };
    gl.tex_sub_image(
        ImageTarget::Tex(TexTarget::T2D, 0),
        0,
        [0, 0, 0],
        [1, 1, 1],
        &p,
    )
    .unwrap();
    quad(&mut gl, 0.0, 1.0);
    let img = gl.read_image();
    assert_eq!(
        img.get_pixel(3, 4).0,
        [255, 0, 0, 255],
        "left: the old texel"
    );
    assert_eq!(img.get_pixel(12, 4).0, green, "right: the new texel");
}

#[test]
fn incomplete_textures_disable_the_unit() {
    let mut gl = ctx(8, 8);
    gl.enable(Cap::Texture(TexTarget::T2D)).unwrap();
    // Default min filter needs mipmaps; only level 0 given: incomplete.
    upload(
        &mut gl,
        GL_RGBA,
        2,
        2,
        PixelFormat::Rgba,
        PixelType::UnsignedByte,
        &[0; 16],
    );
    gl.color(0.0, 0.0, 1.0, 1.0);
    quad(&mut gl, -1.0, 1.0);
    assert_eq!(gl.read_image().get_pixel(4, 4).0, [0, 0, 255, 255]);
}

#[test]
fn modulate_multiplies_like_mesa() {
    let mut gl = textured_gl();
    gl.tex_env(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, &[GL_MODULATE as f32])
        .unwrap();
    upload(
        &mut gl,
        GL_RGBA,
        1,
        1,
        PixelFormat::Rgba,
        PixelType::UnsignedByte,
        &[200, 100, 255, 128],
    );
    gl.color(0.5, 1.0, 0.2, 1.0);
    quad(&mut gl, -1.0, 1.0);
    // FINDINGS §5.3: round(t·c) in float: 200·0.5 = 100, 100, 255·0.2 = 51.
    assert_eq!(gl.read_image().get_pixel(4, 4).0, [100, 100, 51, 128]);
}

#[test]
fn namespaces_share_objects() {
    let a = ctx(4, 4);
    let mut b = Context::builder(4, 4)
        .share_group(&a.share_group())
        .build()
        .unwrap();
    let mut a = a;
    let names = a.gen_textures(1).unwrap();
    a.bind_texture(TexTarget::T2D, names[0]).unwrap();
    assert!(b.is_texture(names[0]).unwrap());
    assert_eq!(
        b.bind_texture(TexTarget::T1D, names[0]),
        Err(Error::InvalidOperation)
    );
    b.delete_textures(&names).unwrap();
    assert!(!a.is_texture(names[0]).unwrap());
}

#[test]
fn textures_from_images_keep_their_orientation() {
    let mut gl = textured_gl();
    // Top half red, bottom half blue, as an image (top row first).
    let img = image::RgbaImage::from_fn(2, 2, |_, y| {
        if y == 0 {
            image::Rgba([255, 0, 0, 255])
        } else {
            image::Rgba([0, 0, 255, 255])
        }
    });
    gl.tex_image_from(ImageTarget::Tex(TexTarget::T2D, 0), 0, GL_RGBA, &img)
        .unwrap();
    quad(&mut gl, -1.0, 1.0);
    let out = gl.read_image();
    assert_eq!(out.get_pixel(8, 1).0, [255, 0, 0, 255], "top");
    assert_eq!(out.get_pixel(8, 6).0, [0, 0, 255, 255], "bottom");
}

#[test]
fn alpha_test_compares_at_8_bits_like_llvmpipe() {
    let mut gl = textured_gl();
    gl.tex_env(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, &[GL_REPLACE as f32])
        .unwrap();
    // Alpha 128 (0.502) against GL_GREATER 0.5: 0.5 rounds to 128, so it fails.
    upload(
        &mut gl,
        GL_RGBA,
        1,
        1,
        PixelFormat::Rgba,
        PixelType::UnsignedByte,
        &[255, 255, 255, 128],
    );
    gl.enable(Cap::AlphaTest).unwrap();
    gl.alpha_func(CompareFunc::Greater, 0.5).unwrap();
    quad(&mut gl, -1.0, 0.0);
    gl.alpha_func(CompareFunc::Gequal, 0.5).unwrap();
    quad(&mut gl, 0.0, 1.0);
    let img = gl.read_image();
    assert_eq!(
        img.get_pixel(3, 4).0,
        [0, 0, 0, 0],
        "GREATER 0.5 rejects 128"
    );
    assert_eq!(
        img.get_pixel(12, 4).0,
        [255, 255, 255, 128],
        "GEQUAL 0.5 keeps it"
    );
    // The reference is clamped to [0,1].
    gl.alpha_func(CompareFunc::Less, 7.0).unwrap();
    assert_eq!(gl.get_floats(GL_ALPHA_TEST_REF).unwrap(), vec![1.0]);
}

/// The sized formats below 8 bits per component keep llvmpipe's resolution
/// (GL 1.5 §3.8.1 lets the GL choose; llvmpipe stores B4G4R4A4, B5G5R5A1,
/// R3G3B2, L4A4): the texels read back quantized, and the size queries say
/// so. Values measured on llvmpipe with every 8-bit input.
#[test]
fn reduced_internal_formats_store_their_resolution() {
    let mut gl = ctx(8, 8);
    gl.pixel_store(GL_UNPACK_ALIGNMENT, 1.0).unwrap();
    let level = |gl: &Context, pname| {
        gl.get_tex_level_parameter(ImageTarget::Tex(TexTarget::T2D, 0), 0, pname)
            .unwrap()
            .1[0] as i32
    };
    let texel = [9u8, 21, 43, 128];
    let cases: [(u32, [u8; 4], [i32; 4]); 6] = [
        (GL_RGBA4, [17, 17, 51, 136], [4, 4, 4, 4]),
        (GL_RGB5_A1, [8, 24, 41, 255], [5, 5, 5, 1]),
        (GL_R3_G3_B2, [0, 36, 85, 255], [3, 3, 2, 0]),
        (GL_RGB5, [8, 24, 41, 255], [5, 5, 5, 0]),
        (GL_RGB10_A2, [9, 21, 43, 170], [8, 8, 8, 2]),
        (GL_RGBA8, texel, [8, 8, 8, 8]),
    ];
    for (internal, want, bits) in cases {
        upload(
            &mut gl,
            internal,
            1,
            1,
            PixelFormat::Rgba,
            PixelType::UnsignedByte,
            &texel,
        );
        assert_eq!(read_back(&mut gl, 1), want, "format {internal:#x}");
        let got = [
            GL_TEXTURE_RED_SIZE,
            GL_TEXTURE_GREEN_SIZE,
            GL_TEXTURE_BLUE_SIZE,
            GL_TEXTURE_ALPHA_SIZE,
        ]
        .map(|p| level(&gl, p));
        assert_eq!(got, bits, "format {internal:#x}");
    }
    // Luminance and alpha at 4 bits each (glGetTexImage returns L as R,
    // with G and B 0: §6.1.4, table 6.1).
    upload(
        &mut gl,
        GL_LUMINANCE4_ALPHA4,
        1,
        1,
        PixelFormat::Rgba,
        PixelType::UnsignedByte,
        &texel,
    );
    assert_eq!(read_back(&mut gl, 1), vec![17, 0, 0, 136]);
    assert_eq!(level(&gl, GL_TEXTURE_LUMINANCE_SIZE), 4);
    assert_eq!(level(&gl, GL_TEXTURE_ALPHA_SIZE), 4);
}

/// Texels that llvmpipe renders into a packed format — glCopyTexImage and
/// GL_GENERATE_MIPMAP are blits there — are converted from 8 bits by its
/// blend stage's `scale_bits` (5 bits truncate, 3 and 2 bits by its own
/// formula), not rounded as uploads are; 4 bits round either way. Values
/// measured on llvmpipe (Mesa 22.3.6) with these four pixels.
#[test]
fn copies_and_generated_levels_quantize_as_llvmpipe_renders() {
    let mut gl = ctx(8, 4);
    gl.pixel_store(GL_UNPACK_ALIGNMENT, 1.0).unwrap();
    let px: [u8; 16] = [
        7, 250, 239, 255, 239, 100, 64, 0, 36, 200, 128, 255, 4, 132, 250, 128,
    ];
    gl.window_pos(0.0, 0.0, 0.0).unwrap();
    gl.draw_pixels(2, 2, PixelFormat::Rgba, PixelType::UnsignedByte, &px)
        .unwrap();
    let t2d = ImageTarget::Tex(TexTarget::T2D, 0);
    let cases: [(u32, [u8; 16], [u8; 4]); 4] = [
        (
            GL_RGB5_A1,
            [
                0, 255, 239, 255, 239, 99, 66, 0, 33, 206, 132, 255, 0, 132, 255, 255,
            ],
            [66, 173, 173, 255],
        ),
        (
            GL_RGB5,
            [
                0, 255, 239, 255, 239, 99, 66, 255, 33, 206, 132, 255, 0, 132, 255, 255,
            ],
            [66, 173, 173, 255],
        ),
        (
            GL_R3_G3_B2,
            [
                0, 255, 255, 255, 219, 109, 85, 255, 36, 182, 170, 255, 0, 146, 255, 255,
            ],
            [73, 182, 170, 255],
        ),
        (
            GL_RGBA4,
            [
                0, 255, 238, 255, 238, 102, 68, 0, 34, 204, 136, 255, 0, 136, 255, 136,
            ],
            [68, 170, 170, 170],
        ),
    ];
    for (internal, copied, level1) in cases {
        gl.copy_tex_image(t2d, 0, internal as i32, 0, 0, 2, 2, 0)
            .unwrap();
        assert_eq!(read_back(&mut gl, 4), copied, "copy into {internal:#x}");
        gl.tex_parameter(TexTarget::T2D, GL_GENERATE_MIPMAP, &[1.0])
            .unwrap();
        upload(
            &mut gl,
            internal,
            2,
            2,
            PixelFormat::Rgba,
            PixelType::UnsignedByte,
            &px,
        );
        let mut l1 = [0u8; 4];
        gl.get_tex_image(t2d, 1, PixelFormat::Rgba, PixelType::UnsignedByte, &mut l1)
            .unwrap();
        assert_eq!(l1, level1, "level 1 of {internal:#x}");
        gl.tex_parameter(TexTarget::T2D, GL_GENERATE_MIPMAP, &[0.0])
            .unwrap();
    }
}
