//! The colour buffer written into an OSMesa caller's buffer by the
//! rasterizer's workers, each tile right after its last command, while it
//! is still in the cache. Done after the frame on one thread, the copy
//! was ~10 % of gears' time; per tile it runs on every worker and reads
//! no memory twice.

use crate::api::BufferFormat;
use crate::framebuffer::{unpack_rgba, Tile};

/// How a caller's buffer holds the image: rows of `row_pixels` pixels in
/// `fmt`, the first row the bottom of the image when `y_up`.
#[derive(Clone, Copy)]
pub(crate) struct OutLayout {
    pub fmt: BufferFormat,
    pub row_pixels: usize,
    pub y_up: bool,
    /// The framebuffer's height (rows are flipped against it).
    pub height: i32,
}

impl OutLayout {
    /// The byte offset of raster pixel (`x`, `row`).
    #[inline]
    pub(crate) fn offset(&self, x: i32, row: i32) -> usize {
        let brow = if self.y_up {
            (self.height - 1 - row) as usize
        } else {
            row as usize
        };
        (brow * self.row_pixels + x as usize) * self.fmt.bytes_per_pixel()
    }
}

/// The caller's buffer: `len` bytes at `ptr`, laid out as `layout`.
pub(crate) struct OutBuffer {
    ptr: *mut u8,
    len: usize,
    layout: OutLayout,
}

// SAFETY: the buffer is only written through `write_tile`, one tile's
// disjoint pixels per call, and outlives every job holding it (see `new`).
unsafe impl Send for OutBuffer {}
// SAFETY: as above: concurrent `write_tile`s touch disjoint bytes.
unsafe impl Sync for OutBuffer {}

impl OutBuffer {
    /// The buffer `dst`, by address: the caller (`Pool::finish_into`)
    /// waits for every tile before its borrow of `dst` ends.
    pub(crate) fn new(dst: &mut [u8], layout: OutLayout) -> Self {
        OutBuffer {
            ptr: dst.as_mut_ptr(),
            len: dst.len(),
            layout,
        }
    }

    /// Writes `tile`'s pixels (rows that do not fit in the buffer are left
    /// out, as OSMesa's smaller buffers would).
    pub(crate) fn write_tile(&self, tile: &Tile) {
        let fmt = self.layout.fmt;
        let bpp = fmt.bytes_per_pixel();
        let n = tile.w as usize;
        // A tile left cleared: its rows are the clear colour, packed once
        // (its own memory is not current, and need not be read).
        let mut packed = [0u8; FILL_PIXELS * 4];
        let pending = tile.pending.color.map(|v| {
            pack_span(fmt, &[v; FILL_PIXELS], &mut packed[..FILL_PIXELS * bpp]);
            &packed[..FILL_PIXELS * bpp]
        });
        for row in tile.y0..tile.y0 + tile.h {
            let o = self.layout.offset(tile.x0, row);
            if o + n * bpp > self.len || tile.x0 as usize + n > self.layout.row_pixels {
                continue;
            }
            // SAFETY: o + n·bpp ≤ len, so the bytes are inside the caller's
            // buffer, which outlives the job (`OutBuffer::new`); they are
            // this tile's pixels of one buffer row (x0 + n ≤ row_pixels),
            // which no other tile writes, and each tile is written by one
            // thread.
            let d = unsafe { std::slice::from_raw_parts_mut(self.ptr.add(o), n * bpp) };
            match pending {
                Some(px) => d
                    .chunks_mut(px.len())
                    .for_each(|c| c.copy_from_slice(&px[..c.len()])),
                None => {
                    let i = tile.index(tile.x0, row);
                    pack_span(fmt, &tile.color[i..i + n], d)
                }
            }
        }
    }
}

/// Pixels of clear colour packed for [`OutBuffer::write_tile`]: a row
/// of the widest tile, copied in one piece.
const FILL_PIXELS: usize = 256;

/// Converts tile colour words to `fmt`, `dst.len() / bpp` of them.
pub(crate) fn pack_span(fmt: BufferFormat, src: &[u32], dst: &mut [u8]) {
    match fmt {
        BufferFormat::Rgba => {
            for (p, s) in dst.chunks_exact_mut(4).zip(src) {
                p.copy_from_slice(&s.to_le_bytes());
            }
        }
        _ => {
            for (p, s) in dst.chunks_exact_mut(fmt.bytes_per_pixel()).zip(src) {
                let [r, g, b, a] = unpack_rgba(*s);
                match fmt {
                    BufferFormat::Bgra => p.copy_from_slice(&[b, g, r, a]),
                    BufferFormat::Argb => p.copy_from_slice(&[a, r, g, b]),
                    BufferFormat::Rgb => p.copy_from_slice(&[r, g, b]),
                    BufferFormat::Bgr => p.copy_from_slice(&[b, g, r]),
                    BufferFormat::Rgb565 => {
                        let v = ((r as u16 >> 3) << 11) | ((g as u16 >> 2) << 5) | (b as u16 >> 3);
                        p.copy_from_slice(&v.to_ne_bytes());
                    }
                    BufferFormat::Rgba => unreachable!(),
                }
            }
        }
    }
}
