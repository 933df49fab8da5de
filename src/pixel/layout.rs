//! Where each group of a client image lives (GL 1.5 §3.6.4 "Unpacking",
//! §3.8.1 for the 3D image parameters, §4.3.2 "Placement in Client
//! Memory"), and which format/type pairs are legal.

use super::ClientImage;
use crate::enums::{PixelFormat, PixelType};
use crate::error::{Error, GlResult};
use crate::state::PixelStore;

/// The bitfields of a packed type (GL 1.5 tables 3.8–3.11).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Packed {
    /// Bytes of the packed element: 1, 2 or 4.
    pub bytes: usize,
    /// Number of fields: 3 or 4.
    pub n: usize,
    /// Width in bits of the k-th field (k = 0 is the "1st component").
    pub bits: [u32; 4],
    /// Its shift from bit 0.
    pub shift: [u32; 4],
}

impl Packed {
    /// Field `k` of the packed value `v`, as an unsigned integer (§3.6.4:
    /// "Each bitfield is interpreted as an unsigned integer value").
    #[inline]
    pub fn field(&self, v: u32, k: usize) -> u32 {
        (v >> self.shift[k]) & self.max(k)
    }

    /// 2^N − 1 for field `k`.
    #[inline]
    pub fn max(&self, k: usize) -> u32 {
        (1u32 << self.bits[k]) - 1
    }
}

/// The bitfields of `t`, or None for a type that is not packed. Non-REV
/// types put the first component in the most significant bits, REV types
/// in the least significant ones (§3.6.4, tables 3.9–3.11).
pub fn packed(t: PixelType) -> Option<Packed> {
    use PixelType::*;
    let (bytes, widths, rev): (usize, &[u32], bool) = match t {
        UnsignedByte332 => (1, &[3, 3, 2], false),
        UnsignedByte233Rev => (1, &[3, 3, 2], true),
        UnsignedShort565 => (2, &[5, 6, 5], false),
        UnsignedShort565Rev => (2, &[5, 6, 5], true),
        UnsignedShort4444 => (2, &[4, 4, 4, 4], false),
        UnsignedShort4444Rev => (2, &[4, 4, 4, 4], true),
        UnsignedShort5551 => (2, &[5, 5, 5, 1], false),
        UnsignedShort1555Rev => (2, &[5, 5, 5, 1], true),
        UnsignedInt8888 => (4, &[8, 8, 8, 8], false),
        UnsignedInt8888Rev => (4, &[8, 8, 8, 8], true),
        UnsignedInt1010102 => (4, &[10, 10, 10, 2], false),
        UnsignedInt2101010Rev => (4, &[10, 10, 10, 2], true),
        _ => return None,
    };
    let n = widths.len();
    let mut p = Packed {
        bytes,
        n,
        bits: [0; 4],
        shift: [0; 4],
    };
    for k in 0..n {
        p.bits[k] = widths[k];
        p.shift[k] = if rev {
            widths[..k].iter().sum()
        } else {
            widths[k + 1..].iter().sum()
        };
    }
    Some(p)
}

/// Bytes of one element of `t` (table 3.5; GL_BITMAP elements live in
/// ubytes, eight to a byte).
pub fn elem_size(t: PixelType) -> usize {
    match t {
        PixelType::UnsignedByte | PixelType::Byte | PixelType::Bitmap => 1,
        PixelType::UnsignedShort | PixelType::Short => 2,
        PixelType::UnsignedInt | PixelType::Int | PixelType::Float => 4,
        p => packed(p).map_or(1, |l| l.bytes),
    }
}

/// The RGBA channel (0 = R … 3 = A) that each element of a group of
/// `f` holds, in memory order (table 3.6). For packed types the same list
/// assigns the fields (table 3.12). Luminance is listed as R: "conversion
/// to RGB" copies it to G and B. Index and depth groups have one element.
pub fn channels(f: PixelFormat) -> &'static [usize] {
    match f {
        PixelFormat::ColorIndex
        | PixelFormat::StencilIndex
        | PixelFormat::DepthComponent
        | PixelFormat::Red
        | PixelFormat::Luminance => &[0],
        PixelFormat::Green => &[1],
        PixelFormat::Blue => &[2],
        PixelFormat::Alpha => &[3],
        PixelFormat::LuminanceAlpha => &[0, 3],
        PixelFormat::Rgb => &[0, 1, 2],
        PixelFormat::Bgr => &[2, 1, 0],
        PixelFormat::Rgba => &[0, 1, 2, 3],
        PixelFormat::Bgra => &[2, 1, 0, 3],
    }
}

/// Whether `f` yields colour components (not indices, not depth).
pub fn is_color(f: PixelFormat) -> bool {
    !matches!(
        f,
        PixelFormat::ColorIndex | PixelFormat::StencilIndex | PixelFormat::DepthComponent
    )
}

/// Whether `f` yields indices.
pub fn is_index(f: PixelFormat) -> bool {
    matches!(f, PixelFormat::ColorIndex | PixelFormat::StencilIndex)
}

/// Whether `f` is LUMINANCE or LUMINANCE_ALPHA.
pub fn is_luminance(f: PixelFormat) -> bool {
    matches!(f, PixelFormat::Luminance | PixelFormat::LuminanceAlpha)
}

/// The format/type rules every command taking a client image shares:
/// - GL_BITMAP with a format other than COLOR_INDEX or STENCIL_INDEX is
///   GL_INVALID_ENUM (§3.6.4; glDrawPixels, glReadPixels refpages);
/// - a packed type whose component count does not match the format is
///   GL_INVALID_OPERATION (§3.6.4, table 3.8): the 3-field types need
///   GL_RGB, the 4-field types GL_RGBA or GL_BGRA (glDrawPixels,
///   glReadPixels, glTexImage2D, glGetTexImage refpages). BGR is refused
///   too, as table 3.8 lists only RGB (Mesa: the same, pixel_errors.c).
///
/// Unknown enums are GL_INVALID_ENUM when decoded (`PixelFormat::try_from`).
/// Rules of one command (GL_COLOR_INDEX readback, GL_STENCIL_INDEX textures,
/// GL_BITMAP textures) are the caller's.
pub fn validate(f: PixelFormat, t: PixelType) -> GlResult {
    if t == PixelType::Bitmap && !is_index(f) {
        return Err(Error::InvalidEnum);
    }
    if let Some(p) = packed(t) {
        let ok = match p.n {
            3 => f == PixelFormat::Rgb,
            _ => matches!(f, PixelFormat::Rgba | PixelFormat::Bgra),
        };
        if !ok {
            return Err(Error::InvalidOperation);
        }
    }
    Ok(())
}

/// Decodes and checks the `format` and `type` of a pixel command in Mesa's
/// order (the spec names the errors, not their order): the type first
/// (GL_INVALID_ENUM), then what the type demands of the format — GL_BITMAP
/// an index format (GL_INVALID_ENUM), a packed type its own component
/// count (GL_INVALID_OPERATION, even when the format is no format at
/// all) — and only then the format itself (GL_INVALID_ENUM).
pub fn decode_format_type(format: u32, ty: u32) -> GlResult<(PixelFormat, PixelType)> {
    use crate::gl::*;
    let t = PixelType::try_from(ty)?;
    if t == PixelType::Bitmap && !matches!(format, GL_COLOR_INDEX | GL_STENCIL_INDEX) {
        return Err(Error::InvalidEnum);
    }
    if let Some(p) = packed(t) {
        let ok = match p.n {
            3 => format == GL_RGB,
            _ => matches!(format, GL_RGBA | GL_BGRA),
        };
        if !ok {
            return Err(Error::InvalidOperation);
        }
    }
    let f = PixelFormat::try_from(format)?;
    validate(f, t)?;
    Ok((f, t))
}

/// The placement of a client image in memory under one set of pixel-store
/// parameters. Offsets are in bytes from the pointer the client passes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Layout {
    pub width: usize,
    pub height: usize,
    pub depth: usize,
    /// Bytes of one element (1 for GL_BITMAP's ubytes).
    pub elem: usize,
    /// Bytes of one group; 0 for GL_BITMAP, whose groups are single bits.
    pub group: usize,
    /// Bytes from the start of one row to the next: k of eq. 3.11 (3.12
    /// for GL_BITMAP).
    pub row_stride: usize,
    /// Bytes from one image to the next (§3.8.1); one image for 1D/2D.
    pub image_stride: usize,
    /// Byte offset of the first group of the first row of the first image:
    /// the skips applied. For GL_BITMAP, the byte holding its row's first bit.
    pub offset: usize,
    /// GL_BITMAP only: index of the first bit used in each row, counted
    /// from the row's first byte in the order LSB_FIRST selects (SKIP_PIXELS).
    pub first_bit: usize,
    /// Bytes the client buffer must hold (0 for an empty image).
    pub size: usize,
    /// SWAP_BYTES, meaningful for elements of 2 or 4 bytes (table 3.7).
    pub swap: bool,
    /// LSB_FIRST, meaningful for GL_BITMAP.
    pub lsb_first: bool,
}

impl Layout {
    /// The layout of `img` under `ps`, after [`validate`]. Sizes saturate,
    /// so an absurd image asks for a buffer no caller has.
    pub fn new(ps: &PixelStore, img: &ClientImage) -> GlResult<Layout> {
        validate(img.format, img.ty)?;
        let (w, h, d) = (img.width, img.height, img.depth);
        let elem = elem_size(img.ty);
        let bitmap = img.ty == PixelType::Bitmap;
        let group = match (bitmap, packed(img.ty)) {
            (true, _) => 0,
            (false, Some(_)) => elem,
            (false, None) => elem * channels(img.format).len(),
        };
        let nz = |v: i32, dflt: usize| if v > 0 { v as usize } else { dflt };
        let l = nz(ps.row_length, w);
        let a = ps.alignment.max(1) as usize;
        let row_stride = if bitmap {
            // eq. 3.12: k = a ⌈l / 8a⌉
            a.saturating_mul(l.div_ceil(a.saturating_mul(8)))
        } else {
            // eq. 3.11: k = nl if s ≥ a, else (a/s) ⌈snl/a⌉ elements.
            let row_bytes = l.saturating_mul(group);
            if elem >= a {
                row_bytes
            } else {
                row_bytes.div_ceil(a).saturating_mul(a)
            }
        };
        // §3.8.1: IMAGE_HEIGHT and SKIP_IMAGES apply to 3D images only.
        let (rows, skip_images) = if img.three_d {
            (nz(ps.image_height, h), ps.skip_images.max(0) as usize)
        } else {
            (h, 0)
        };
        let image_stride = rows.saturating_mul(row_stride);
        let skip_rows = ps.skip_rows.max(0) as usize;
        let skip_pixels = ps.skip_pixels.max(0) as usize;
        let mut offset = skip_images
            .saturating_mul(image_stride)
            .saturating_add(skip_rows.saturating_mul(row_stride));
        let (first_bit, last_row) = if bitmap {
            offset = offset.saturating_add(skip_pixels / 8);
            let fb = skip_pixels % 8;
            (fb, (fb + w).div_ceil(8))
        } else {
            offset = offset.saturating_add(skip_pixels.saturating_mul(group));
            (0, w.saturating_mul(group))
        };
        let size = if w == 0 || h == 0 || d == 0 {
            0
        } else {
            offset
                .saturating_add((d - 1).saturating_mul(image_stride))
                .saturating_add((h - 1).saturating_mul(row_stride))
                .saturating_add(last_row)
        };
        Ok(Layout {
            width: w,
            height: h,
            depth: d,
            elem,
            group,
            row_stride,
            image_stride,
            offset,
            first_bit,
            size,
            swap: ps.swap_bytes && elem > 1,
            lsb_first: ps.lsb_first,
        })
    }

    /// Byte offset of the first group of row `y` (0 = the first row in
    /// memory, the bottom one for images) of image `z`.
    #[inline]
    pub fn row(&self, y: usize, z: usize) -> usize {
        self.offset + z * self.image_stride + y * self.row_stride
    }

    /// Bytes one row's groups span from [`Layout::row`].
    #[inline]
    pub fn row_bytes(&self) -> usize {
        if self.group == 0 {
            (self.first_bit + self.width).div_ceil(8)
        } else {
            self.width * self.group
        }
    }

    /// Groups in the image.
    #[inline]
    pub fn groups(&self) -> usize {
        self.width * self.height * self.depth
    }

    /// GL_INVALID_OPERATION unless a client buffer of `len` bytes holds the
    /// image (the Rust API's check; C callers pass a buffer of [`Layout::size`]).
    pub fn check_len(&self, len: usize) -> GlResult {
        if len < self.size {
            Err(Error::InvalidOperation)
        } else {
            Ok(())
        }
    }

    /// GL_BITMAP: the byte (from the row start) and mask of element `i`.
    /// The elements of a ubyte run from its most significant bit down,
    /// or from the least significant up with LSB_FIRST (§3.6.4).
    #[inline]
    pub fn bit(&self, i: usize) -> (usize, u8) {
        let b = self.first_bit + i;
        let m = if self.lsb_first {
            1u8 << (b % 8)
        } else {
            0x80u8 >> (b % 8)
        };
        (b / 8, m)
    }

    /// Calls `f` with each row's bytes, image after image, first row first.
    /// `buf` must hold [`Layout::size`] bytes.
    pub fn for_each_row<'a>(&self, buf: &'a [u8], mut f: impl FnMut(&'a [u8])) {
        if self.groups() == 0 {
            return;
        }
        let n = self.row_bytes();
        for z in 0..self.depth {
            for y in 0..self.height {
                let o = self.row(y, z);
                f(&buf[o..o + n]);
            }
        }
    }

    /// [`Layout::for_each_row`] for writing; `f` also gets the row index
    /// (counting on through the images).
    pub fn for_each_row_mut(&self, buf: &mut [u8], mut f: impl FnMut(usize, &mut [u8])) {
        if self.groups() == 0 {
            return;
        }
        let n = self.row_bytes();
        for z in 0..self.depth {
            for y in 0..self.height {
                let o = self.row(y, z);
                f(z * self.height + y, &mut buf[o..o + n]);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use PixelFormat as F;
    use PixelType as T;

    const FORMATS: [F; 13] = [
        F::ColorIndex,
        F::StencilIndex,
        F::DepthComponent,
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

    fn ps(align: i32) -> PixelStore {
        PixelStore {
            alignment: align,
            ..PixelStore::default()
        }
    }

    fn lay(ps: &PixelStore, f: F, t: T, w: usize, h: usize) -> Layout {
        Layout::new(ps, &ClientImage::new_2d(f, t, w, h)).unwrap()
    }

    #[test]
    fn bitmap_needs_an_index_format() {
        // §3.6.4 / glDrawPixels, glReadPixels refpages: GL_INVALID_ENUM.
        // Mesa (pixel_errors.c): E for every other format in every command.
        for f in FORMATS {
            let want = if is_index(f) {
                Ok(())
            } else {
                Err(Error::InvalidEnum)
            };
            assert_eq!(validate(f, T::Bitmap), want, "{f:?}");
        }
    }

    #[test]
    fn packed_types_need_a_matching_format() {
        // Table 3.8 and the refpages: GL_INVALID_OPERATION otherwise; BGR is
        // refused for the 3-field types (Mesa too, pixel_errors.c).
        for t in PACKED {
            let n = packed(t).unwrap().n;
            for f in FORMATS {
                let ok = match n {
                    3 => f == F::Rgb,
                    _ => f == F::Rgba || f == F::Bgra,
                };
                let want = if ok {
                    Ok(())
                } else {
                    Err(Error::InvalidOperation)
                };
                assert_eq!(validate(f, t), want, "{f:?} {t:?}");
            }
        }
        for t in [T::UnsignedByte, T::Byte, T::UnsignedShort, T::Short]
            .into_iter()
            .chain([T::UnsignedInt, T::Int, T::Float])
        {
            for f in FORMATS {
                assert_eq!(validate(f, t), Ok(()), "{f:?} {t:?}");
            }
        }
        // The layout refuses what validate refuses.
        let e = Layout::new(
            &ps(4),
            &ClientImage::new_2d(F::Bgr, T::UnsignedShort565, 1, 1),
        );
        assert_eq!(e, Err(Error::InvalidOperation));
    }

    #[test]
    fn packed_field_positions() {
        // Tables 3.9-3.11, first component first.
        let shifts = |t| {
            let p = packed(t).unwrap();
            (p.bytes, p.shift[..p.n].to_vec(), p.bits[..p.n].to_vec())
        };
        assert_eq!(
            shifts(T::UnsignedByte332),
            (1, vec![5, 2, 0], vec![3, 3, 2])
        );
        assert_eq!(
            shifts(T::UnsignedByte233Rev),
            (1, vec![0, 3, 6], vec![3, 3, 2])
        );
        assert_eq!(
            shifts(T::UnsignedShort565),
            (2, vec![11, 5, 0], vec![5, 6, 5])
        );
        assert_eq!(
            shifts(T::UnsignedShort565Rev),
            (2, vec![0, 5, 11], vec![5, 6, 5])
        );
        assert_eq!(shifts(T::UnsignedShort4444).1, vec![12, 8, 4, 0]);
        assert_eq!(shifts(T::UnsignedShort4444Rev).1, vec![0, 4, 8, 12]);
        assert_eq!(shifts(T::UnsignedShort5551).1, vec![11, 6, 1, 0]);
        assert_eq!(shifts(T::UnsignedShort1555Rev).1, vec![0, 5, 10, 15]);
        assert_eq!(shifts(T::UnsignedInt8888).1, vec![24, 16, 8, 0]);
        assert_eq!(shifts(T::UnsignedInt8888Rev).1, vec![0, 8, 16, 24]);
        assert_eq!(shifts(T::UnsignedInt1010102).1, vec![22, 12, 2, 0]);
        assert_eq!(shifts(T::UnsignedInt2101010Rev).1, vec![0, 10, 20, 30]);
        let p = packed(T::UnsignedShort1555Rev).unwrap();
        assert_eq!(
            (p.field(0x8000, 3), p.field(0x001f, 0), p.field(0x7c00, 2)),
            (1, 31, 31)
        );
    }

    #[test]
    fn row_stride_follows_alignment() {
        // Eq. 3.11: 3 RGB ubytes = 9 bytes, padded to the alignment.
        for (a, k) in [(1, 9), (2, 10), (4, 12), (8, 16)] {
            let l = lay(&ps(a), F::Rgb, T::UnsignedByte, 3, 2);
            assert_eq!((l.row_stride, l.size), (k, k + 9), "alignment {a}");
        }
        // s ≥ a: no padding (k = nl) — 3 RGB shorts at alignment 2, floats at 4.
        assert_eq!(lay(&ps(2), F::Rgb, T::Short, 3, 2).row_stride, 18);
        assert_eq!(lay(&ps(4), F::Rgb, T::Float, 3, 2).row_stride, 36);
        // s < a: 3 RGB shorts (18 bytes) at alignment 8 → 24.
        assert_eq!(lay(&ps(8), F::Rgb, T::Short, 3, 2).row_stride, 24);
        // A packed group is one element: 3 565 pixels = 6 bytes → 8 at 4.
        assert_eq!(lay(&ps(4), F::Rgb, T::UnsignedShort565, 3, 1).row_stride, 8);
    }

    #[test]
    fn row_length_and_skips() {
        let p = PixelStore {
            row_length: 5,
            skip_pixels: 2,
            skip_rows: 3,
            alignment: 4,
            ..PixelStore::default()
        };
        // Rows of 5 LA shorts = 20 bytes; start 3 rows + 2 groups in.
        let l = lay(&p, F::LuminanceAlpha, T::UnsignedShort, 2, 2);
        assert_eq!((l.group, l.row_stride, l.offset), (4, 20, 68));
        assert_eq!(l.size, 68 + 20 + 8);
        assert_eq!((l.row(1, 0), l.row_bytes()), (88, 8));
    }

    #[test]
    fn images_only_in_3d() {
        let p = PixelStore {
            image_height: 4,
            skip_images: 2,
            alignment: 1,
            ..PixelStore::default()
        };
        // 3D: an image is 4 rows of 2 RGBA ubytes = 32 bytes; skip 2 of them.
        let i3 = ClientImage::new_3d(F::Rgba, T::UnsignedByte, 2, 3, 2);
        let l = Layout::new(&p, &i3).unwrap();
        assert_eq!((l.image_stride, l.offset), (32, 64));
        assert_eq!(l.size, 64 + 32 + 2 * 8 + 8);
        assert_eq!(l.row(2, 1), 64 + 32 + 16);
        // 2D commands ignore IMAGE_HEIGHT and SKIP_IMAGES (§3.8.1).
        let l = lay(&p, F::Rgba, T::UnsignedByte, 2, 3);
        assert_eq!((l.offset, l.size), (0, 24));
        // IMAGE_HEIGHT 0: images are `height` rows.
        let p0 = PixelStore {
            image_height: 0,
            ..p
        };
        assert_eq!(Layout::new(&p0, &i3).unwrap().image_stride, 24);
    }

    #[test]
    fn bitmap_rows_are_bits() {
        // Eq. 3.12: k = a⌈l/8a⌉ bytes.
        for (a, k) in [(1, 2), (2, 2), (4, 4), (8, 8)] {
            let l = lay(&ps(a), F::ColorIndex, T::Bitmap, 10, 3);
            assert_eq!((l.group, l.row_stride), (0, k), "alignment {a}");
            assert_eq!(l.size, 2 * k + 2);
        }
        let p = PixelStore {
            row_length: 20,
            skip_pixels: 11,
            skip_rows: 1,
            alignment: 1,
            ..PixelStore::default()
        };
        // 20 bits = 3 bytes a row; skip 1 row and 11 bits = 1 byte + 3 bits.
        let l = lay(&p, F::StencilIndex, T::Bitmap, 6, 2);
        assert_eq!((l.row_stride, l.offset, l.first_bit), (3, 4, 3));
        // Bits 3..9 of the row span 2 bytes.
        assert_eq!((l.row_bytes(), l.size), (2, 4 + 3 + 2));
        assert_eq!(l.bit(0), (0, 0x10));
        assert_eq!(l.bit(5), (1, 0x80));
        let l = lay(
            &PixelStore {
                lsb_first: true,
                ..p
            },
            F::StencilIndex,
            T::Bitmap,
            6,
            2,
        );
        assert_eq!(
            (l.bit(0), l.bit(4), l.bit(5)),
            ((0, 0x08), (0, 0x80), (1, 0x01))
        );
    }

    #[test]
    fn empty_and_absurd_images() {
        let p = PixelStore {
            skip_rows: 100,
            ..ps(4)
        };
        let l = lay(&p, F::Rgba, T::UnsignedByte, 0, 5);
        assert_eq!(l.size, 0);
        // Nothing is visited, so an empty buffer is fine.
        l.for_each_row(&[], |_| panic!("row visited"));
        let huge = PixelStore {
            row_length: i32::MAX,
            skip_rows: i32::MAX,
            image_height: i32::MAX,
            skip_images: i32::MAX,
            ..ps(8)
        };
        let i = ClientImage::new_3d(F::Rgba, T::Float, 1 << 30, 1 << 30, 1 << 30);
        assert_eq!(Layout::new(&huge, &i).unwrap().size, usize::MAX);
        // Swapping is meaningless for bytes.
        let sw = PixelStore {
            swap_bytes: true,
            ..ps(4)
        };
        assert!(!lay(&sw, F::Rgba, T::UnsignedByte, 1, 1).swap);
        assert!(lay(&sw, F::Rgba, T::UnsignedShort, 1, 1).swap);
    }
}
