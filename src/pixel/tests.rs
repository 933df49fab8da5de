//! Unpack and pack: every format × type, round trips, hand-computed packed
//! values, the pixel-store parameters, errors, and values measured on Mesa
//! 22.3.6 llvmpipe by the probes in `harness/c-tests/probes/` (each check
//! names its probe and section).

use super::convert::Elem;
use super::layout::{channels, packed, Layout};
use super::pack::{pack_depth, pack_depth24, pack_index, pack_rgba, pack_rgba8, Luminance};
use super::unpack::{unpack_depth, unpack_index, unpack_rgba, unpack_rgba8};
use super::ClientImage;
use crate::enums::{PixelFormat as F, PixelType as T};
use crate::error::Error;
use crate::math::unorm8;
use crate::state::PixelStore;

const COLOR_FORMATS: [F; 10] = [
    F::Red,
    F::Green,
    F::Blue,
    F::Alpha,
    F::Rgb,
    F::Rgba,
    F::Bgr,
    F::Bgra,
    F::Luminance,
    F::LuminanceAlpha,
];
const PLAIN: [T; 7] = [
    T::UnsignedByte,
    T::Byte,
    T::UnsignedShort,
    T::Short,
    T::UnsignedInt,
    T::Int,
    T::Float,
];
const PACKED: [T; 12] = [
    T::UnsignedByte332,
    T::UnsignedByte233Rev,
    T::UnsignedShort565,
    T::UnsignedShort565Rev,
    T::UnsignedShort4444,
    T::UnsignedShort4444Rev,
    T::UnsignedShort5551,
    T::UnsignedShort1555Rev,
    T::UnsignedInt8888,
    T::UnsignedInt8888Rev,
    T::UnsignedInt1010102,
    T::UnsignedInt2101010Rev,
];

/// Tightly packed rows.
fn ps1() -> PixelStore {
    PixelStore {
        alignment: 1,
        ..PixelStore::default()
    }
}

fn img(f: F, t: T, w: usize) -> ClientImage {
    ClientImage::new_2d(f, t, w, 1)
}

fn rgba(ps: &PixelStore, i: &ClientImage, src: &[u8]) -> Vec<[f32; 4]> {
    let mut v = Vec::new();
    unpack_rgba(ps, i, src, &mut v).unwrap();
    v
}

fn rgba8(ps: &PixelStore, i: &ClientImage, src: &[u8]) -> Vec<[u8; 4]> {
    let mut v = Vec::new();
    unpack_rgba8(ps, i, src, &mut v).unwrap();
    v
}

/// `n` elements of a type, as native-endian bytes.
fn bytes<E: Elem>(v: &[E]) -> Vec<u8> {
    let mut b = vec![0u8; v.len() * E::SIZE];
    for (c, e) in b.chunks_exact_mut(E::SIZE).zip(v) {
        e.put(c, false);
    }
    b
}

/// A pseudo-random byte sequence (xorshift).
fn noise(n: usize, seed: u32) -> Vec<u8> {
    let mut s = seed | 1;
    (0..n)
        .map(|_| {
            s ^= s << 13;
            s ^= s >> 17;
            s ^= s << 5;
            s as u8
        })
        .collect()
}

/// Every value of a packed type of 1 or 2 bytes, or 4096 of a 4-byte one.
fn packed_values(bytes: usize) -> Vec<u8> {
    match bytes {
        1 => (0..=255u8).collect(),
        2 => bytes_of_u16((0..=u16::MAX).collect()),
        _ => noise(4 * 4096, 7),
    }
}

fn bytes_of_u16(v: Vec<u16>) -> Vec<u8> {
    bytes(&v)
}

fn formats_of(t: T) -> Vec<F> {
    match packed(t) {
        Some(p) if p.n == 3 => vec![F::Rgb],
        Some(_) => vec![F::Rgba, F::Bgra],
        None => COLOR_FORMATS.to_vec(),
    }
}

// ------------------------------------------------------------ unpack, float

#[test]
fn every_format_and_type_unpacks() {
    // Conversion to RGB and final expansion (§3.6.4): missing R, G, B are 0,
    // A is 1, L goes to R, G and B. 1.0 in every type is the element max.
    let ones: [(T, Vec<u8>); 7] = [
        (T::UnsignedByte, vec![255; 4]),
        (T::Byte, bytes(&[127i8; 4])),
        (T::UnsignedShort, bytes(&[u16::MAX; 4])),
        (T::Short, bytes(&[i16::MAX; 4])),
        (T::UnsignedInt, bytes(&[u32::MAX; 4])),
        (T::Int, bytes(&[i32::MAX; 4])),
        (T::Float, bytes(&[1.0f32; 4])),
    ];
    let want = |f: F| match f {
        F::Red => [1.0, 0.0, 0.0, 1.0],
        F::Green => [0.0, 1.0, 0.0, 1.0],
        F::Blue => [0.0, 0.0, 1.0, 1.0],
        F::Alpha => [0.0, 0.0, 0.0, 1.0],
        _ => [1.0; 4],
    };
    for (t, src) in &ones {
        for f in COLOR_FORMATS {
            let i = img(f, *t, 1);
            assert_eq!(rgba(&ps1(), &i, src), [want(f)], "{f:?} {t:?}");
            let w8 = want(f).map(|c| (c * 255.0) as u8);
            assert_eq!(rgba8(&ps1(), &i, src), [w8], "{f:?} {t:?}");
        }
    }
    // Distinct elements land in their channels (Mesa agrees: pixel_unpack.c F).
    let d = [51u8, 102, 153, 204];
    let got = |f| rgba8(&ps1(), &img(f, T::UnsignedByte, 1), &d)[0];
    assert_eq!(got(F::Red), [51, 0, 0, 255]);
    assert_eq!(got(F::Green), [0, 51, 0, 255]);
    assert_eq!(got(F::Blue), [0, 0, 51, 255]);
    assert_eq!(got(F::Alpha), [0, 0, 0, 51]);
    assert_eq!(got(F::Luminance), [51, 51, 51, 255]);
    assert_eq!(got(F::LuminanceAlpha), [51, 51, 51, 102]);
    assert_eq!(got(F::Rgb), [51, 102, 153, 255]);
    assert_eq!(got(F::Bgr), [153, 102, 51, 255]);
    assert_eq!(got(F::Rgba), [51, 102, 153, 204]);
    assert_eq!(got(F::Bgra), [153, 102, 51, 204]);
    // Every packed type in each of its formats.
    for t in PACKED {
        for f in formats_of(t) {
            let p = packed(t).unwrap();
            let src = vec![0xff; p.bytes];
            assert_eq!(rgba(&ps1(), &img(f, t, 1), &src), [[1.0; 4]], "{t:?} {f:?}");
        }
    }
}

#[test]
fn unsigned_elements_scale_by_the_reciprocal() {
    // Mesa: c · (1/(2^b − 1)) in f32, not c / (2^b − 1) (pixel_unpack.c A:
    // 0 misses of 256 and 65536; the quotient misses 126 and 512).
    let v = rgba(&ps1(), &img(F::Red, T::UnsignedByte, 1), &[3]);
    // 3 → 0x1.818184p-7, 257 → 0x1.0101p-8.
    assert_eq!(v[0][0], f32::from_bits(0x3c40_c0c2));
    assert_ne!(v[0][0], 3.0 / 255.0);
    let v = rgba(&ps1(), &img(F::Red, T::UnsignedShort, 1), &bytes(&[257u16]));
    assert_eq!(v[0][0], f32::from_bits(0x3b80_8080));
    // UNSIGNED_INT through f32: 1 → 2^-32, 0xffffff00 → 0x1.fffffep-1.
    let u = [1u32, 0xffff_ff00, 0xffff_fffe, 0x8000_0000];
    let v = rgba(&ps1(), &img(F::Rgba, T::UnsignedInt, 1), &bytes(&u));
    assert_eq!(
        v[0],
        [2f32.powi(-32), f32::from_bits(0x3f7f_ffff), 1.0, 0.5]
    );
}

#[test]
fn signed_elements_follow_mesa_not_table_2_9() {
    // Mesa: max(c/(2^(b−1) − 1), −1), not (2c + 1)/(2^b − 1) (pixel_unpack.c
    // A: BYTE c=-128 → -1, -127 → -1, -1 → -0x1.020408p-7, 1 → 0x1.020408p-7,
    // 63 → 0x1.fbf7fp-2, 64 → 0x1.020408p-1; RGBA8 0 0 0 2 126 129).
    let b = [-128i8, -127, -1, 0, 1, 63, 64, 127];
    let i = img(F::Red, T::Byte, 8);
    let f: Vec<f32> = rgba(&ps1(), &i, &bytes(&b)).iter().map(|c| c[0]).collect();
    let h = |x: u32| f32::from_bits(x);
    assert_eq!(
        f,
        [
            -1.0,
            -1.0,
            -h(0x3c01_0204),
            0.0,
            h(0x3c01_0204),
            h(0x3efd_fbf8),
            h(0x3f01_0204),
            1.0
        ]
    );
    let b8: Vec<u8> = rgba8(&ps1(), &i, &bytes(&b)).iter().map(|c| c[0]).collect();
    assert_eq!(b8, [0, 0, 0, 0, 2, 126, 129, 255]);
    // SHORT 1 → 0x1.0002p-15, 16384 → 0x1.0002p-1 (RGBA8 0, 128).
    let s = img(F::Rgba, T::Short, 1);
    let v = rgba(&ps1(), &s, &bytes(&[1i16, 16384, -32768, 32767]));
    assert_eq!(v[0], [h(0x3800_0100), h(0x3f00_0100), -1.0, 1.0]);
    assert_eq!(
        rgba8(&ps1(), &s, &bytes(&[1i16, 16384, -1, 32767]))[0],
        [0, 128, 0, 255]
    );
    // INT: 1 → 2^-31, -1 → -2^-31, 2^30 → 0.5, INT_MIN → -1.
    let i = img(F::Rgba, T::Int, 1);
    let v = rgba(&ps1(), &i, &bytes(&[1i32, -1, 1 << 30, i32::MIN]));
    assert_eq!(v[0], [2f32.powi(-31), -(2f32.powi(-31)), 0.5, -1.0]);
}

#[test]
fn floats_pass_unclamped() {
    // The clamp belongs to the final conversion, after scale and bias.
    let f = [-1.5f32, 2.0, 0.25, f32::INFINITY];
    let v = rgba(&ps1(), &img(F::Rgba, T::Float, 1), &bytes(&f));
    assert_eq!(v[0], f);
    // RGBA8 clamps (Mesa: -1.5 → 0, 1.5 → 255, 0.5/255 → 0: pixel_unpack.c A).
    let f = [-1.5f32, 1.5, 0.5, 0.5 / 255.0];
    assert_eq!(
        rgba8(&ps1(), &img(F::Rgba, T::Float, 1), &bytes(&f))[0],
        [0, 255, 128, 0]
    );
}

// ------------------------------------------------------------ unpack, 8-bit

#[test]
fn rgba8_equals_float_then_unorm8_for_8_and_16_bit_types() {
    // Exhaustive: every byte in every format (the fast paths included),
    // every BYTE, USHORT and SHORT value.
    let all: Vec<u8> = (0..=255).collect();
    for f in COLOR_FORMATS {
        let n = channels(f).len();
        let src: Vec<u8> = all.iter().cycle().take(256 * n).copied().collect();
        let i = img(f, T::UnsignedByte, 256);
        let want: Vec<[u8; 4]> = rgba(&ps1(), &i, &src)
            .iter()
            .map(|c| c.map(unorm8))
            .collect();
        assert_eq!(rgba8(&ps1(), &i, &src), want, "{f:?}");
    }
    let check = |t: T, src: Vec<u8>, n: usize| {
        let i = img(F::Red, t, n);
        let f: Vec<[u8; 4]> = rgba(&ps1(), &i, &src)
            .iter()
            .map(|c| c.map(unorm8))
            .collect();
        assert_eq!(rgba8(&ps1(), &i, &src), f, "{t:?}");
    };
    check(T::Byte, all.clone(), 256);
    check(
        T::UnsignedShort,
        bytes(&(0..=u16::MAX).collect::<Vec<_>>()),
        65536,
    );
    check(
        T::Short,
        bytes(&(i16::MIN..=i16::MAX).collect::<Vec<_>>()),
        65536,
    );
}

#[test]
fn rgba8_equals_float_then_unorm8_for_packed_fields_of_2_3_4_8_10_bits() {
    for t in PACKED {
        let p = packed(t).unwrap();
        if p.bits[..p.n].iter().any(|&b| b == 5 || b == 6) {
            continue;
        }
        let src = packed_values(p.bytes);
        for f in formats_of(t) {
            let i = img(f, t, src.len() / p.bytes);
            let want: Vec<[u8; 4]> = rgba(&ps1(), &i, &src)
                .iter()
                .map(|c| c.map(unorm8))
                .collect();
            assert_eq!(rgba8(&ps1(), &i, &src), want, "{t:?} {f:?}");
        }
    }
}

#[test]
fn rgba8_replicates_5_and_6_bit_fields_like_mesa() {
    // Mesa stores 5-bit 3 as 24 (bit replication) where rne(3/31·255) = 25:
    // pixel_unpack.c D (5_6_5 into RGBA8, 0 misses for replication) and
    // pixel_pack.c L (glDrawPixels of 5_6_5: 64/64 pixels replicated).
    let v: Vec<u16> = [3u16, 7, 24].iter().map(|r| r << 11).collect();
    let got = rgba8(&ps1(), &img(F::Rgb, T::UnsignedShort565, 3), &bytes(&v));
    assert_eq!(got.iter().map(|c| c[0]).collect::<Vec<_>>(), [24, 57, 198]);
    let floats = rgba(&ps1(), &img(F::Rgb, T::UnsignedShort565, 3), &bytes(&v));
    assert_eq!(
        floats.iter().map(|c| unorm8(c[0])).collect::<Vec<_>>(),
        [25, 58, 197]
    );
    // 6-bit green: 4g + g/16.
    let v: Vec<u16> = (0..64u16).map(|g| g << 5).collect();
    let got = rgba8(&ps1(), &img(F::Rgb, T::UnsignedShort565, 64), &bytes(&v));
    for (g, c) in got.iter().enumerate() {
        assert_eq!(c[1] as usize, 4 * g + g / 16);
    }
}

#[test]
fn rgba8_rounds_32_bit_integers_like_mesa() {
    // pixel_unpack.c A (UNSIGNED_INT, INT → RGBA8: integer rounding, 0
    // misses) and pixel_pack.c L (glDrawPixels of the same values: 127 17 35).
    let u = [2_147_483_647u32, 294_752_657, 581_083_870, u32::MAX];
    let i = img(F::Rgba, T::UnsignedInt, 1);
    assert_eq!(rgba8(&ps1(), &i, &bytes(&u))[0], [127, 17, 35, 255]);
    // Through the float path these give 128 18 34 255.
    assert_eq!(
        rgba(&ps1(), &i, &bytes(&u))[0].map(unorm8),
        [128, 18, 34, 255]
    );
    let i = img(F::Rgba, T::Int, 1);
    assert_eq!(
        rgba8(
            &ps1(),
            &i,
            &bytes(&[1_073_741_823i32, -5, 1 << 30, i32::MAX])
        )[0],
        [127, 0, 128, 255]
    );
}

// ------------------------------------------------------------ packed, by hand

#[test]
fn packed_types_by_hand() {
    // Tables 3.9-3.12: (type, format, value) → RGBA8 (fields of 4 and 8
    // bits replicate exactly: 4-bit x → 17x).
    let cases: [(T, F, u32, [u8; 4]); 16] = [
        (T::UnsignedByte332, F::Rgb, 0xe0, [255, 0, 0, 255]), // R in bits 7-5
        (T::UnsignedByte332, F::Rgb, 0x03, [0, 0, 255, 255]), // B in bits 1-0
        (T::UnsignedByte233Rev, F::Rgb, 0x07, [255, 0, 0, 255]), // R in bits 2-0
        (T::UnsignedByte233Rev, F::Rgb, 0xc0, [0, 0, 255, 255]), // B in bits 7-6
        (T::UnsignedShort565, F::Rgb, 0xf800, [255, 0, 0, 255]),
        (T::UnsignedShort565Rev, F::Rgb, 0x001f, [255, 0, 0, 255]),
        (T::UnsignedShort4444, F::Rgba, 0x1234, [17, 34, 51, 68]),
        (T::UnsignedShort4444, F::Bgra, 0x1234, [51, 34, 17, 68]),
        (T::UnsignedShort4444Rev, F::Rgba, 0x1234, [68, 51, 34, 17]),
        (T::UnsignedShort5551, F::Rgba, 0x0001, [0, 0, 0, 255]),
        (T::UnsignedShort1555Rev, F::Rgba, 0x8000, [0, 0, 0, 255]),
        (T::UnsignedShort1555Rev, F::Bgra, 0x001f, [0, 0, 255, 0]),
        (
            T::UnsignedInt8888,
            F::Rgba,
            0x1122_3344,
            [0x11, 0x22, 0x33, 0x44],
        ),
        (
            T::UnsignedInt8888Rev,
            F::Rgba,
            0x1122_3344,
            [0x44, 0x33, 0x22, 0x11],
        ),
        (
            T::UnsignedInt8888Rev,
            F::Bgra,
            0x1122_3344,
            [0x22, 0x33, 0x44, 0x11],
        ),
        (
            T::UnsignedInt1010102,
            F::Rgba,
            0xffc0_0002,
            [255, 0, 0, 170],
        ),
    ];
    for (t, f, v, want) in cases {
        let p = packed(t).unwrap();
        let src = v.to_ne_bytes();
        let src = match p.bytes {
            1 => vec![v as u8],
            2 => (v as u16).to_ne_bytes().to_vec(),
            _ => src.to_vec(),
        };
        assert_eq!(
            rgba8(&ps1(), &img(f, t, 1), &src),
            [want],
            "{t:?} {f:?} {v:#x}"
        );
    }
    // 2_10_10_10_REV: R in bits 0-9, A in 30-31.
    let v = (3u32 << 30) | (512 << 20) | 1023;
    let c = rgba(
        &ps1(),
        &img(F::Rgba, T::UnsignedInt2101010Rev, 1),
        &v.to_ne_bytes(),
    )[0];
    assert_eq!(c, [1.0, 0.0, 512.0 * (1.0 / 1023.0), 1.0]);
}

// ------------------------------------------------------------ round trips

#[test]
fn lossless_types_round_trip() {
    // unpack → pack gives the input back: every byte in every colour
    // format (L taken as R), through the 8-bit and the float paths.
    for f in COLOR_FORMATS {
        let n = channels(f).len();
        let src = noise(300 * n, 3);
        let i = img(f, T::UnsignedByte, 300);
        let mut out = vec![0u8; src.len()];
        pack_rgba8(
            &ps1(),
            &i,
            &rgba8(&ps1(), &i, &src),
            Luminance::Red,
            &mut out,
        )
        .unwrap();
        assert_eq!(out, src, "{f:?} 8-bit");
        out.fill(0);
        pack_rgba(
            &ps1(),
            &i,
            &rgba(&ps1(), &i, &src),
            Luminance::Red,
            &mut out,
        )
        .unwrap();
        assert_eq!(out, src, "{f:?} float");
    }
    // Every USHORT, and SHORT/BYTE ≥ 0, through float.
    let us = bytes(&(0..=u16::MAX).collect::<Vec<_>>());
    let ss = bytes(&(0..=i16::MAX).collect::<Vec<_>>());
    let bs = bytes(&(0..=i8::MAX).collect::<Vec<_>>());
    for (t, src) in [(T::UnsignedShort, us), (T::Short, ss), (T::Byte, bs)] {
        let i = img(F::Alpha, t, src.len() / super::layout::elem_size(t));
        let mut out = vec![0u8; src.len()];
        pack_rgba(
            &ps1(),
            &i,
            &rgba(&ps1(), &i, &src),
            Luminance::Sum,
            &mut out,
        )
        .unwrap();
        assert_eq!(out, src, "{t:?}");
    }
    // Floats in [0,1].
    let fs = bytes(&[0.0f32, 0.1, 0.5, 1.0, 1e-30, 0.999_999_9]);
    let i = img(F::Rgb, T::Float, 2);
    let mut out = vec![0u8; fs.len()];
    pack_rgba(&ps1(), &i, &rgba(&ps1(), &i, &fs), Luminance::Red, &mut out).unwrap();
    assert_eq!(out, fs);
}

#[test]
fn every_format_and_type_packs() {
    // RGBA8 → client memory → RGBA8 gives each format's channels back for
    // the types that hold 8 bits losslessly (L taken as R; missing R, G, B
    // come back 0, A 255).
    let px: Vec<[u8; 4]> = noise(4 * 256, 11)
        .chunks_exact(4)
        .map(|c| [c[0], c[1], c[2], c[3]])
        .collect();
    for f in COLOR_FORMATS {
        for t in [
            T::UnsignedByte,
            T::UnsignedShort,
            T::Short,
            T::UnsignedInt,
            T::Int,
            T::Float,
        ] {
            let i = img(f, t, px.len());
            let mut mem = vec![0u8; Layout::new(&ps1(), &i).unwrap().size];
            pack_rgba8(&ps1(), &i, &px, Luminance::Red, &mut mem).unwrap();
            let want: Vec<[u8; 4]> = px
                .iter()
                .map(|c| {
                    let mut e = [0, 0, 0, 255];
                    for &ch in channels(f) {
                        e[ch] = c[ch];
                    }
                    if super::layout::is_luminance(f) {
                        e[1] = e[0];
                        e[2] = e[0];
                    }
                    e
                })
                .collect();
            assert_eq!(rgba8(&ps1(), &i, &mem), want, "{f:?} {t:?}");
        }
    }
}

#[test]
fn packed_values_round_trip() {
    // Every value of the 8- and 16-bit packed types (4096 of the 32-bit
    // ones) through float; through 8 bits where every field has ≤ 8 bits.
    for t in PACKED {
        let p = packed(t).unwrap();
        let src = packed_values(p.bytes);
        for f in formats_of(t) {
            let i = img(f, t, src.len() / p.bytes);
            let mut out = vec![0u8; src.len()];
            pack_rgba(
                &ps1(),
                &i,
                &rgba(&ps1(), &i, &src),
                Luminance::Red,
                &mut out,
            )
            .unwrap();
            assert_eq!(out, src, "{t:?} {f:?} float");
            if p.bits.iter().all(|&b| b <= 8) {
                out.fill(0);
                pack_rgba8(
                    &ps1(),
                    &i,
                    &rgba8(&ps1(), &i, &src),
                    Luminance::Red,
                    &mut out,
                )
                .unwrap();
                assert_eq!(out, src, "{t:?} {f:?} 8-bit");
            }
        }
    }
}

#[test]
fn depth_and_index_round_trip() {
    let us: Vec<u16> = (0..=u16::MAX).collect();
    let di = img(F::DepthComponent, T::UnsignedShort, us.len());
    let mut z = Vec::new();
    unpack_depth(&ps1(), &di, &bytes(&us), &mut z).unwrap();
    let mut out = vec![0u8; us.len() * 2];
    pack_depth(&ps1(), &di, &z, &mut out).unwrap();
    assert_eq!(out, bytes(&us));
    for t in PLAIN.into_iter().chain([T::Bitmap]) {
        let idx: Vec<u32> = (0..40)
            .map(|k| if t == T::Bitmap { (k % 3) & 1 } else { k * 3 })
            .collect();
        let i = img(F::StencilIndex, t, idx.len());
        let size = Layout::new(&ps1(), &i).unwrap().size;
        let mut mem = vec![0u8; size];
        pack_index(&ps1(), &i, &idx, &mut mem).unwrap();
        let mut back = Vec::new();
        unpack_index(&ps1(), &i, &mem, &mut back).unwrap();
        assert_eq!(back, idx, "{t:?}");
    }
}

// ------------------------------------------------------------ pixel store

#[test]
fn unpack_honours_alignment_row_length_and_skips() {
    // 3×2 RGB ubytes with padding bytes 0xEE that must not show.
    for (a, k) in [(1usize, 9usize), (2, 10), (4, 12), (8, 16)] {
        let ps = PixelStore {
            alignment: a as i32,
            ..PixelStore::default()
        };
        let mut src = vec![0xEE; k + 9];
        for y in 0..2 {
            for x in 0..9 {
                src[y * k + x] = (10 * y + x) as u8;
            }
        }
        let v = rgba8(
            &ps,
            &ClientImage::new_2d(F::Rgb, T::UnsignedByte, 3, 2),
            &src,
        );
        assert_eq!(v[2], [6, 7, 8, 255], "alignment {a}");
        assert_eq!(v[3], [10, 11, 12, 255], "alignment {a}");
    }
    // Row length 4, skip 1 pixel and 2 rows, RGBA shorts.
    let ps = PixelStore {
        row_length: 4,
        skip_pixels: 1,
        skip_rows: 2,
        alignment: 8,
        ..PixelStore::default()
    };
    let vals: Vec<u16> = (0..4 * 4 * 4).map(|k| k * 1000).collect();
    let v = rgba(
        &ps,
        &ClientImage::new_2d(F::Rgba, T::UnsignedShort, 2, 2),
        &bytes(&vals),
    );
    let at = |px: u16| [0, 1, 2, 3].map(|c| ((px * 4 + c) * 1000) as f32 * (1.0 / 65535.0));
    assert_eq!(v, [at(9), at(10), at(13), at(14)]);
}

#[test]
fn unpack_honours_image_height_and_skip_images() {
    // 3D: images of IMAGE_HEIGHT 3 rows of 2 luminance bytes; skip 1 image.
    let ps = PixelStore {
        image_height: 3,
        skip_images: 1,
        alignment: 1,
        ..PixelStore::default()
    };
    let src: Vec<u8> = (0..18).collect();
    let v = rgba8(
        &ps,
        &ClientImage::new_3d(F::Luminance, T::UnsignedByte, 2, 2, 2),
        &src,
    );
    let l: Vec<u8> = v.iter().map(|c| c[0]).collect();
    assert_eq!(l, [6, 7, 8, 9, 12, 13, 14, 15]);
    // The same store for a 2D image: no image skip.
    let v = rgba8(
        &ps,
        &ClientImage::new_2d(F::Luminance, T::UnsignedByte, 2, 2),
        &src,
    );
    assert_eq!(v.iter().map(|c| c[0]).collect::<Vec<_>>(), [0, 1, 2, 3]);
}

#[test]
fn swap_bytes_for_2_and_4_byte_elements() {
    let ps = PixelStore {
        swap_bytes: true,
        alignment: 1,
        ..PixelStore::default()
    };
    let sw16 = |v: u16| v.swap_bytes().to_ne_bytes();
    // UNSIGNED_SHORT 0x00ff stored swapped reads as 255/65535.
    let v = rgba(&ps, &img(F::Red, T::UnsignedShort, 1), &sw16(0x00ff));
    assert_eq!(v[0][0], 255.0 * (1.0 / 65535.0));
    // Packed 565: the whole element is swapped before the fields are cut.
    assert_eq!(
        rgba8(&ps, &img(F::Rgb, T::UnsignedShort565, 1), &sw16(0xf800)),
        [[255, 0, 0, 255]]
    );
    // 4-byte: 8_8_8_8, INT and FLOAT.
    let v = 0x1122_3344u32.swap_bytes().to_ne_bytes();
    assert_eq!(
        rgba8(&ps, &img(F::Rgba, T::UnsignedInt8888, 1), &v),
        [[0x11, 0x22, 0x33, 0x44]]
    );
    let f = 0.25f32.to_bits().swap_bytes().to_ne_bytes();
    assert_eq!(rgba(&ps, &img(F::Alpha, T::Float, 1), &f)[0][3], 0.25);
    let i = (1i32 << 30).swap_bytes().to_ne_bytes();
    assert_eq!(rgba(&ps, &img(F::Red, T::Int, 1), &i)[0][0], 0.5);
    // Bytes are never swapped.
    assert_eq!(
        rgba8(&ps, &img(F::LuminanceAlpha, T::UnsignedByte, 1), &[1, 2]),
        [[1, 1, 1, 2]]
    );
    // And packing swaps back.
    let mut out = [0u8; 2];
    pack_rgba8(
        &ps,
        &img(F::Rgb, T::UnsignedShort565, 1),
        &[[255, 0, 0, 255]],
        Luminance::Red,
        &mut out,
    )
    .unwrap();
    assert_eq!(out, sw16(0xf800));
    let mut out = [0u8; 4];
    pack_depth24(
        &ps,
        &img(F::DepthComponent, T::UnsignedInt, 1),
        &[0x40_0000],
        &mut out,
    )
    .unwrap();
    assert_eq!(out, 0x4000_0040u32.swap_bytes().to_ne_bytes());
}

#[test]
fn bitmaps_msb_or_lsb_first_with_skip_pixels() {
    // Measured with glBitmap (same unpacking, pixel_pack.c G): bytes 0xA5
    // 0x0F, 12 bits.
    let src = [0xA5u8, 0x0F];
    let bits = |lsb: bool, skip: i32| {
        let ps = PixelStore {
            lsb_first: lsb,
            skip_pixels: skip,
            alignment: 1,
            ..PixelStore::default()
        };
        let mut v = Vec::new();
        unpack_index(
            &ps,
            &img(F::ColorIndex, T::Bitmap, 12 - skip as usize),
            &src,
            &mut v,
        )
        .unwrap();
        v.iter()
            .map(|b| char::from(b'0' + *b as u8))
            .collect::<String>()
    };
    assert_eq!(bits(false, 0), "101001010000");
    assert_eq!(bits(false, 3), "001010000");
    assert_eq!(bits(true, 0), "101001011111");
    assert_eq!(bits(true, 3), "001011111");
    // Rows of a bitmap start at alignment boundaries (eq. 3.12): 9 bits wide,
    // alignment 2 → 2-byte rows.
    let ps = PixelStore {
        alignment: 2,
        ..PixelStore::default()
    };
    let mut v = Vec::new();
    unpack_index(
        &ps,
        &ClientImage::new_2d(F::StencilIndex, T::Bitmap, 9, 2),
        &[0xff, 0x80, 0x01, 0x00],
        &mut v,
    )
    .unwrap();
    assert_eq!(v, [1, 1, 1, 1, 1, 1, 1, 1, 1, 0, 0, 0, 0, 0, 0, 0, 1, 0]);
    // Packing a bitmap keeps the bits it does not own.
    let mut out = [0xffu8, 0xff];
    let ps = PixelStore {
        skip_pixels: 2,
        alignment: 1,
        ..PixelStore::default()
    };
    pack_index(
        &ps,
        &img(F::StencilIndex, T::Bitmap, 3),
        &[0, 1, 0],
        &mut out,
    )
    .unwrap();
    assert_eq!(out, [0b1101_0111, 0xff]);
}

// ------------------------------------------------------------ depth, index

#[test]
fn depth_unpack_matches_mesa() {
    // pixel_unpack.c H/H2 (DEPTH_COMPONENT32F read back as FLOAT, before its
    // clamp): UBYTE c/255; BYTE c == 0 ? 0 : (2c+1)/255 (1 → 3/255, 64 →
    // 129/255); SHORT likewise; UINT in double; INT (2.0f·c + 1)/(2^32 − 2).
    let z = |t: T, src: Vec<u8>| {
        let mut v = Vec::new();
        let n = src.len() / super::layout::elem_size(t);
        unpack_depth(&ps1(), &img(F::DepthComponent, t, n), &src, &mut v).unwrap();
        v
    };
    let h = f32::from_bits;
    assert_eq!(
        z(T::UnsignedByte, vec![1, 128]),
        [h(0x3b80_8081), h(0x3f00_8081)]
    );
    assert_eq!(
        z(T::Byte, bytes(&[1i8, 64, 0, 127])),
        [h(0x3c40_c0c2), h(0x3f01_8182), 0.0, 1.0]
    );
    assert_eq!(z(T::Short, bytes(&[1i16])), [h(0x3840_00c0)]);
    assert_eq!(z(T::UnsignedShort, bytes(&[32768u16])), [h(0x3f00_0080)]);
    assert_eq!(
        z(T::UnsignedInt, bytes(&[1_073_741_888u32])),
        [h(0x3e80_0001)]
    );
    assert_eq!(
        z(T::Int, bytes(&[0i32, 1])),
        [2f32.powi(-32), h(0x3040_0000)]
    );
    // Negative values stay negative: the clamp follows DEPTH_SCALE/BIAS.
    assert!(z(T::Byte, bytes(&[-1i8]))[0] < 0.0);
    assert_eq!(z(T::Float, bytes(&[1.5f32])), [1.5]);
}

#[test]
fn depth24_pack_matches_mesa() {
    // pixel_pack.c K: glClearDepth 0.25, 0.5, 1/3, 0.75, 1 (z24 0x400000,
    // 0x800000, 0x555554, 0xbfffff, 0xffffff) read back in each type.
    let z24 = [0x40_0000u32, 0x80_0000, 0x55_5554, 0xbf_ffff, 0xff_ffff];
    let read = |t: T| {
        let i = img(F::DepthComponent, t, 5);
        let mut out = vec![0u8; 5 * super::layout::elem_size(t)];
        pack_depth24(&ps1(), &i, &z24, &mut out).unwrap();
        out
    };
    assert_eq!(read(T::UnsignedByte), [0x3f, 0x7f, 0x54, 0xbf, 0xff]);
    assert_eq!(read(T::Byte), [0x1f, 0x3f, 0x29, 0x5f, 0x7f]);
    assert_eq!(
        read(T::UnsignedShort),
        bytes(&[0x4000u16, 0x8000, 0x5555, 0xbfff, 0xffff])
    );
    assert_eq!(
        read(T::Short),
        bytes(&[0x1fffi16, 0x3fff, 0x2aa9, 0x5fff, 0x7fff])
    );
    assert_eq!(
        read(T::UnsignedInt),
        bytes(&[
            0x4000_0040u32,
            0x8000_0080,
            0x5555_5455,
            0xbfff_ffbf,
            0xffff_ffff
        ])
    );
    assert_eq!(
        read(T::Int),
        bytes(&[
            0x2000_003fi32,
            0x4000_007f,
            0x2aaa_aa3f,
            0x5fff_ffff,
            0x7fff_ffff
        ])
    );
    let h = f32::from_bits;
    assert_eq!(
        read(T::Float),
        bytes(&[h(0x3e80_0001), h(0x3f00_0001), h(0x3eaa_aaa9), 0.75, 1.0])
    );
    // pixel_pack.c K2: UNSIGNED_SHORT rounds (0x2a09af → 10762, 0xe3ab41 → 58282).
    let i = img(F::DepthComponent, T::UnsignedShort, 2);
    let mut out = [0u8; 4];
    pack_depth24(&ps1(), &i, &[0x2a_09af, 0xe3_ab41], &mut out).unwrap();
    assert_eq!(out.to_vec(), bytes(&[10762u16, 58282]));
}

#[test]
fn index_unpack_matches_mesa() {
    // pixel_pack.c G: glDrawPixels(GL_STENCIL_INDEX) then the 8-bit stencil.
    let idx = |t: T, src: Vec<u8>| {
        let mut v = Vec::new();
        let n = src.len() / super::layout::elem_size(t);
        unpack_index(&ps1(), &img(F::StencilIndex, t, n), &src, &mut v).unwrap();
        v.iter().map(|&i| i & 0xff).collect::<Vec<_>>()
    };
    let f = [0.0f32, 1.4, 1.5, 1.6, 2.5, -1.0, 255.9, 300.0];
    assert_eq!(idx(T::Float, bytes(&f)), [0, 1, 1, 1, 2, 255, 255, 44]);
    let b = [-1i8, -128, 5, 127, -2, 0, 1, 2];
    assert_eq!(idx(T::Byte, bytes(&b)), [255, 128, 5, 127, 254, 0, 1, 2]);
    let s = [-1i16, 263, 0x1234, -32768, 255, 256, 0, 1];
    assert_eq!(idx(T::Short, bytes(&s)), [255, 7, 52, 0, 255, 0, 0, 1]);
    let i = [-1i32, 0x1234_5678, 0x100, 0x1ff, i32::MIN, 0, 1, 2];
    assert_eq!(idx(T::Int, bytes(&i)), [255, 120, 0, 255, 0, 0, 1, 2]);
}

#[test]
fn index_pack_masks_per_table_4_5() {
    // pixel_pack.c G2: stencil 200 and 5 read as BYTE → 72 5; SHORT 200 5.
    let read = |t: T, v: &[u32]| {
        let i = img(F::StencilIndex, t, v.len());
        let mut out = vec![0u8; v.len() * super::layout::elem_size(t)];
        pack_index(&ps1(), &i, v, &mut out).unwrap();
        out
    };
    assert_eq!(read(T::Byte, &[200, 5]), [72, 5]);
    assert_eq!(read(T::Short, &[200, 0x1_8005]), bytes(&[200i16, 0x0005]));
    assert_eq!(read(T::Int, &[u32::MAX]), bytes(&[i32::MAX]));
    assert_eq!(read(T::UnsignedByte, &[0x1ff]), [0xff]);
    assert_eq!(read(T::Float, &[200]), bytes(&[200.0f32]));
}

// ------------------------------------------------------------ pack, colour

#[test]
fn pack_from_rgba8_matches_mesa() {
    // pixel_pack.c J: glReadPixels(GL_RGBA) of an RGBA8 framebuffer holding
    // every byte value; these formulas missed 0 of 1024.
    let all: Vec<[u8; 4]> = (0..64)
        .map(|k| [4 * k, 4 * k + 1, 4 * k + 2, 4 * k + 3].map(|v| v as u8))
        .collect();
    let read = |t: T| {
        let i = img(F::Rgba, t, 64);
        let mut out = vec![0u8; 256 * super::layout::elem_size(t)];
        pack_rgba8(&ps1(), &i, &all, Luminance::Sum, &mut out).unwrap();
        out
    };
    let c: Vec<u32> = (0..256).collect();
    let m = |f: &dyn Fn(u32) -> u32| c.iter().map(|&c| f(c)).collect::<Vec<u32>>();
    assert_eq!(
        read(T::UnsignedShort),
        bytes(
            &m(&|c| 257 * c)
                .iter()
                .map(|&v| v as u16)
                .collect::<Vec<_>>()
        )
    );
    assert_eq!(read(T::UnsignedInt), bytes(&m(&|c| 0x0101_0101 * c)));
    assert_eq!(
        read(T::Byte),
        m(&|c| (127 * c + 127) / 255)
            .iter()
            .map(|&v| v as u8)
            .collect::<Vec<_>>()
    );
    assert_eq!(
        read(T::Short),
        bytes(
            &m(&|c| (32767 * c + 127) / 255)
                .iter()
                .map(|&v| v as i16)
                .collect::<Vec<_>>()
        )
    );
    assert_eq!(read(T::Int), bytes(&m(&|c| 8_421_504 * c + c / 2)));
    let fl: Vec<f32> = c.iter().map(|&c| c as f32 * (1.0 / 255.0)).collect();
    assert_eq!(read(T::Float), bytes(&fl));
    // The samples the probe printed against older formulas.
    let at = |t: T, k: usize| {
        read(t)[k * super::layout::elem_size(t)..][..super::layout::elem_size(t)].to_vec()
    };
    assert_eq!([254, 18, 2].map(|k| at(T::Byte, k)[0]), [127, 9, 1]);
    assert_eq!(at(T::Short, 254), bytes(&[32639i16]));
    assert_eq!(at(T::Int, 5), bytes(&[42_107_522i32]));
    assert_eq!(at(T::Float, 30), bytes(&[f32::from_bits(0x3df0_f0f2)]));
    // Bitfields: < 8 bits round, 10 bits replicate (49 → 196, not 197).
    let px = [[49u8, 56, 63, 255]];
    let mut out = [0u8; 4];
    pack_rgba8(
        &ps1(),
        &img(F::Rgba, T::UnsignedInt1010102, 1),
        &px,
        Luminance::Sum,
        &mut out,
    )
    .unwrap();
    assert_eq!(
        u32::from_ne_bytes(out),
        (196 << 22) | (224 << 12) | (252 << 2) | 3
    );
    let mut out = [0u8; 2];
    pack_rgba8(
        &ps1(),
        &img(F::Rgb, T::UnsignedShort565, 1),
        &[[3, 2, 255, 0]],
        Luminance::Sum,
        &mut out,
    )
    .unwrap();
    // R 3 → (3·31 + 127)/255 = 0, G 2 → (2·63 + 127)/255 = 0, B 255 → 31.
    assert_eq!(u16::from_ne_bytes(out), 31);
}

#[test]
fn luminance_readback_sums_like_mesa() {
    // pixel_pack.c E: framebuffer (10,20,30,40) and (200,100,50,250).
    let px = [[10u8, 20, 30, 40], [200, 100, 50, 250]];
    let read = |f: F, t: T, lum: Luminance| {
        let i = img(f, t, 2);
        let mut out = vec![0u8; Layout::new(&ps1(), &i).unwrap().size];
        pack_rgba8(&ps1(), &i, &px, lum, &mut out).unwrap();
        out
    };
    assert_eq!(
        read(F::Luminance, T::UnsignedByte, Luminance::Sum),
        [60, 255]
    );
    assert_eq!(
        read(F::LuminanceAlpha, T::UnsignedByte, Luminance::Sum),
        [60, 40, 255, 250]
    );
    // FLOAT: the f32 sum 10·(1/255) + 20·(1/255) + 30·(1/255) = 0x1.e1e1e4p-3.
    assert_eq!(
        read(F::Luminance, T::Float, Luminance::Sum),
        bytes(&[f32::from_bits(0x3e70_f0f2), 1.0])
    );
    assert_eq!(
        read(F::Luminance, T::UnsignedShort, Luminance::Sum),
        bytes(&[15420u16, 65535])
    );
    // glGetTexImage takes L = R: 10 200 and 10 40 200 250.
    assert_eq!(
        read(F::Luminance, T::UnsignedByte, Luminance::Red),
        [10, 200]
    );
    assert_eq!(
        read(F::LuminanceAlpha, T::UnsignedByte, Luminance::Red),
        [10, 40, 200, 250]
    );
    // L sums the clamped components (pixel_lum_clamp.c: 0.8, not 0.5).
    let i = img(F::Luminance, T::Float, 1);
    let mut out = [0u8; 4];
    pack_rgba(
        &ps1(),
        &i,
        &[[-0.3, 0.6, 0.2, 1.0]],
        Luminance::Sum,
        &mut out,
    )
    .unwrap();
    assert_eq!(f32::from_ne_bytes(out), 0.6 + 0.2);
}

#[test]
fn pack_from_float_rounds_to_nearest_even_in_f32() {
    // pixel_pack.c M: RGBA32F texture read back per type, 0 misses for
    // rne(f·max) in f32 (except Mesa's overflow of 1.0 in 32-bit types,
    // where softgl saturates).
    let px = [[0.5f32, 1.0 / 3.0, 1.0, -0.25]];
    let read = |t: T| {
        let i = img(F::Rgba, t, 1);
        let mut out = vec![0u8; 4 * super::layout::elem_size(t)];
        pack_rgba(&ps1(), &i, &px, Luminance::Sum, &mut out).unwrap();
        out
    };
    assert_eq!(read(T::UnsignedByte), [128, 85, 255, 0]);
    assert_eq!(read(T::Byte), [64, 42, 127, 0]);
    assert_eq!(read(T::UnsignedShort), bytes(&[32768u16, 21845, 65535, 0]));
    assert_eq!(read(T::Short), bytes(&[16384i16, 10922, 32767, 0]));
    assert_eq!(
        read(T::UnsignedInt),
        bytes(&[1u32 << 31, 1_431_655_808, u32::MAX, 0])
    );
    assert_eq!(read(T::Int), bytes(&[1i32 << 30, 715_827_904, i32::MAX, 0]));
    assert_eq!(read(T::Float), bytes(&[0.5f32, 1.0 / 3.0, 1.0, 0.0]));
    let mut out = [0u8; 2];
    pack_rgba(
        &ps1(),
        &img(F::Rgba, T::UnsignedShort4444, 1),
        &px,
        Luminance::Sum,
        &mut out,
    )
    .unwrap();
    assert_eq!(u16::from_ne_bytes(out), (8 << 12) | (5 << 8) | (15 << 4));
}

#[test]
fn pack_writes_only_its_groups() {
    // Alignment padding and skipped groups keep their bytes (§4.3.2).
    let ps = PixelStore {
        alignment: 4,
        row_length: 3,
        skip_pixels: 1,
        skip_rows: 1,
        ..PixelStore::default()
    };
    let i = ClientImage::new_2d(F::Rgb, T::UnsignedByte, 2, 2);
    let lay = Layout::new(&ps, &i).unwrap();
    let mut out = vec![0xEE; lay.size + 4];
    let src = [[1, 2, 3, 0], [4, 5, 6, 0], [7, 8, 9, 0], [10, 11, 12, 0]];
    pack_rgba8(&ps, &i, &src, Luminance::Sum, &mut out).unwrap();
    let mut want = vec![0xEE; lay.size + 4];
    want[15..21].copy_from_slice(&[1, 2, 3, 4, 5, 6]);
    want[27..33].copy_from_slice(&[7, 8, 9, 10, 11, 12]);
    assert_eq!(out, want);
}

// ------------------------------------------------------------ errors

#[test]
fn errors() {
    let mut v4 = Vec::new();
    let mut vf = Vec::new();
    let mut vi = Vec::new();
    let e = |r: crate::error::GlResult| r.unwrap_err();
    // Format/type rules.
    assert_eq!(
        e(unpack_rgba(
            &ps1(),
            &img(F::Rgba, T::Bitmap, 1),
            &[0],
            &mut v4
        )),
        Error::InvalidEnum
    );
    assert_eq!(
        e(unpack_rgba(
            &ps1(),
            &img(F::Rgba, T::UnsignedShort565, 1),
            &[0; 2],
            &mut v4
        )),
        Error::InvalidOperation
    );
    assert_eq!(
        e(unpack_depth(
            &ps1(),
            &img(F::DepthComponent, T::Bitmap, 1),
            &[0],
            &mut vf
        )),
        Error::InvalidEnum
    );
    assert_eq!(
        e(unpack_index(
            &ps1(),
            &img(F::StencilIndex, T::UnsignedInt8888, 1),
            &[0; 4],
            &mut vi
        )),
        Error::InvalidOperation
    );
    // The wrong kind of format for the function.
    assert_eq!(
        e(unpack_rgba(
            &ps1(),
            &img(F::DepthComponent, T::Float, 1),
            &[0; 4],
            &mut v4
        )),
        Error::InvalidOperation
    );
    assert_eq!(
        e(unpack_depth(
            &ps1(),
            &img(F::Rgba, T::Float, 1),
            &[0; 16],
            &mut vf
        )),
        Error::InvalidOperation
    );
    assert_eq!(
        e(unpack_index(
            &ps1(),
            &img(F::Red, T::Float, 1),
            &[0; 4],
            &mut vi
        )),
        Error::InvalidOperation
    );
    // Short buffers.
    assert_eq!(
        e(unpack_rgba(
            &ps1(),
            &img(F::Rgb, T::Float, 2),
            &[0; 23],
            &mut v4
        )),
        Error::InvalidOperation
    );
    let mut out = [0u8; 7];
    let i = img(F::Rgba, T::UnsignedByte, 2);
    assert_eq!(
        e(pack_rgba8(
            &ps1(),
            &i,
            &[[0; 4]; 2],
            Luminance::Sum,
            &mut out
        )),
        Error::InvalidOperation
    );
    let mut out = [0u8; 8];
    assert_eq!(
        e(pack_rgba8(
            &ps1(),
            &i,
            &[[0; 4]; 1],
            Luminance::Sum,
            &mut out
        )),
        Error::InvalidOperation
    );
    assert_eq!(
        e(pack_depth24(
            &ps1(),
            &img(F::Rgba, T::UnsignedInt, 1),
            &[0],
            &mut out
        )),
        Error::InvalidOperation
    );
    // An empty image needs no buffer.
    unpack_rgba8(
        &ps1(),
        &img(F::Rgba, T::UnsignedByte, 0),
        &[],
        &mut Vec::new(),
    )
    .unwrap();
}
