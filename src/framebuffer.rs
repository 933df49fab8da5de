//! The framebuffer: colour (RGBA8), depth (Z24 in a u32) and stencil (S8),
//! stored as tiles so that each rasterizer thread owns whole tiles.
//!
//! Coordinates here are *raster* coordinates: x to the right, y **down**
//! from the top row of the buffer (llvmpipe's convention, FINDINGS §0.1).
//! GL window row `g` (0 = bottom) is raster row `height − 1 − g`.

use parking_lot::Mutex;

/// One tile: a `w × h` block at raster position (`x0`, `y0`), row-major.
pub struct Tile {
    pub x0: i32,
    pub y0: i32,
    pub w: i32,
    pub h: i32,
    /// RGBA8, one `u32` per pixel holding the bytes r, g, b, a in memory order.
    pub color: Vec<u32>,
    /// 24-bit depth in the low bits (empty without a depth buffer).
    pub depth: Vec<u32>,
    /// 8-bit stencil (empty without a stencil buffer).
    pub stencil: Vec<u8>,
    /// Whole-tile clears not yet written into the buffers above. Whoever
    /// reads or writes `color`, `depth` or `stencil` calls
    /// [`Tile::materialize`] first (`for_each_span`, the rasterizer's
    /// commands); the copy-out reads a pending colour directly.
    pub pending: Pending,
}

/// A tile's pending whole-tile clear: per buffer, the value every pixel
/// holds, not yet stored (None: the buffer's memory is current). A
/// glClear per frame then costs no fill where nothing is drawn, and the
/// depth of such a tile is never written at all.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Pending {
    pub color: Option<u32>,
    pub depth: Option<u32>,
    pub stencil: Option<u8>,
}

impl Pending {
    #[inline]
    pub fn is_none(&self) -> bool {
        self.color.is_none() && self.depth.is_none() && self.stencil.is_none()
    }
}

impl Tile {
    /// Stores the pending clear values, so that the buffers hold every
    /// pixel's value.
    // Inlined, so that in the rasterizer (`run_tile_fma`) the fills are
    // compiled as AVX2 stores, as the clears' own were.
    #[inline(always)]
    pub fn materialize(&mut self) {
        if !self.pending.is_none() {
            self.fill_pending();
        }
    }

    #[inline(always)]
    fn fill_pending(&mut self) {
        let p = std::mem::take(&mut self.pending);
        if let Some(v) = p.color {
            self.color.fill(v);
        }
        if let Some(z) = p.depth {
            self.depth.fill(z);
        }
        if let Some(s) = p.stencil {
            self.stencil.fill(s);
        }
    }

    #[inline]
    pub fn index(&self, x: i32, y: i32) -> usize {
        ((y - self.y0) * self.w + (x - self.x0)) as usize
    }
}

/// Packs RGBA8 bytes into the tile's colour word.
#[inline]
pub fn pack_rgba(c: [u8; 4]) -> u32 {
    u32::from_le_bytes(c)
}

/// Unpacks a tile colour word into RGBA8 bytes.
#[inline]
pub fn unpack_rgba(v: u32) -> [u8; 4] {
    v.to_le_bytes()
}

/// A zero-filled buffer of `n` values; GL_OUT_OF_MEMORY if it cannot be allocated.
fn zeroed<T: Clone + Default>(n: usize) -> Result<Vec<T>, crate::Error> {
    let mut v = Vec::new();
    v.try_reserve_exact(n)
        .map_err(|_| crate::Error::OutOfMemory)?;
    v.resize(n, T::default());
    Ok(v)
}

/// The buffers of a context.
pub struct Framebuffer {
    pub width: i32,
    pub height: i32,
    pub tile_size: i32,
    pub tiles_x: i32,
    pub tiles_y: i32,
    pub tiles: Vec<Mutex<Tile>>,
    pub depth_bits: u32,
    pub stencil_bits: u32,
}

impl Framebuffer {
    /// Allocates the buffers; `Err` if the memory cannot be reserved.
    pub fn new(
        width: i32,
        height: i32,
        tile_size: i32,
        depth_bits: u32,
        stencil_bits: u32,
    ) -> Result<Self, crate::Error> {
        let tiles_x = (width + tile_size - 1) / tile_size;
        let tiles_y = (height + tile_size - 1) / tile_size;
        let mut tiles = Vec::new();
        tiles
            .try_reserve((tiles_x * tiles_y) as usize)
            .map_err(|_| crate::Error::OutOfMemory)?;
        for ty in 0..tiles_y {
            for tx in 0..tiles_x {
                let x0 = tx * tile_size;
                let y0 = ty * tile_size;
                let w = tile_size.min(width - x0);
                let h = tile_size.min(height - y0);
                let n = (w * h) as usize;
                let color = zeroed(n)?;
                let depth = zeroed(if depth_bits > 0 { n } else { 0 })?;
                let stencil = zeroed(if stencil_bits > 0 { n } else { 0 })?;
                tiles.push(Mutex::new(Tile {
                    x0,
                    y0,
                    w,
                    h,
                    color,
                    depth,
                    stencil,
                    pending: Pending::default(),
                }));
            }
        }
        Ok(Framebuffer {
            width,
            height,
            tile_size,
            tiles_x,
            tiles_y,
            tiles,
            depth_bits,
            stencil_bits,
        })
    }

    /// Calls `f(tile, raster_row, x0, n, index)` for every tile row segment
    /// of `n` pixels starting at `x0` (tile index `index`) that intersects
    /// the rectangle [x, x+w) × [y, y+h) (raster coordinates). Each tile is
    /// locked while its segments are visited, its pending clear stored
    /// first. Every access to the buffers outside the rasterizer goes
    /// through here.
    pub fn for_each_span(
        &self,
        x: i32,
        y: i32,
        w: i32,
        h: i32,
        mut f: impl FnMut(&mut Tile, i32, i32, i32, usize),
    ) {
        let (x1, y1) = ((x + w).min(self.width), (y + h).min(self.height));
        let (x, y) = (x.max(0), y.max(0));
        if x >= x1 || y >= y1 {
            return;
        }
        let ts = self.tile_size;
        for ty in (y / ts)..=((y1 - 1) / ts) {
            for tx in (x / ts)..=((x1 - 1) / ts) {
                let mut tile = self.tiles[(ty * self.tiles_x + tx) as usize].lock();
                tile.materialize();
                let sx0 = x.max(tile.x0);
                let sx1 = x1.min(tile.x0 + tile.w);
                for row in y.max(tile.y0)..y1.min(tile.y0 + tile.h) {
                    let i = tile.index(sx0, row);
                    f(&mut tile, row, sx0, sx1 - sx0, i);
                }
            }
        }
    }
}
