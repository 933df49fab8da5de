//! The accumulation buffer (GL 1.5 §4.2.4): glAccum, glClearAccum, and
//! its part of glClear.
//!
//! As Mesa 22.3's OSMesa, the buffer holds 16-bit signed normalized RGBA
//! (GL_ACCUM_*_BITS = 16 whatever size was asked for) and the arithmetic
//! is Mesa's `main/accum.c`, measured to the bit: values are stored by
//! truncation toward zero (`(GLshort)(x * 32767)`), sums wrap around in
//! 16 bits instead of clamping (LOAD 0.7 then ACCUM 0.6 of a white pixel
//! returns 0), GL_RETURN scales by value/32767 and converts like a colour
//! (clamped, rounded to nearest even).

use crate::context::Context;
use crate::dlist::compile;
use crate::error::{Error, GlResult};
use crate::framebuffer::unpack_rgba;
use crate::gl::*;
use crate::math::unorm8;

/// The accumulation buffer: one signed 16-bit RGBA value per pixel, rows
/// bottom first (GL window coordinates). Empty when the context has none.
#[derive(Clone, Debug, Default)]
pub struct AccumBuffer {
    pub width: i32,
    pub data: Vec<[i16; 4]>,
}

impl AccumBuffer {
    /// A zeroed `w × h` buffer, or none when `bits` is 0.
    pub fn new(w: i32, h: i32, bits: u32) -> GlResult<Self> {
        let mut data = Vec::new();
        if bits > 0 {
            let n = (w as usize) * (h as usize);
            data.try_reserve_exact(n).map_err(|_| Error::OutOfMemory)?;
            data.resize(n, [0; 4]);
        }
        Ok(AccumBuffer { width: w, data })
    }

    pub fn exists(&self) -> bool {
        !self.data.is_empty()
    }

    /// GL_ACCUM_{RED,GREEN,BLUE,ALPHA}_BITS.
    pub fn bits(&self) -> u32 {
        if self.exists() {
            16
        } else {
            0
        }
    }
}

/// glAccum operations.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum AccumOp {
    Accum,
    Load,
    Return,
    Mult,
    Add,
}

impl TryFrom<u32> for AccumOp {
    type Error = Error;
    fn try_from(v: u32) -> GlResult<Self> {
        Ok(match v {
            GL_ACCUM => AccumOp::Accum,
            GL_LOAD => AccumOp::Load,
            GL_RETURN => AccumOp::Return,
            GL_MULT => AccumOp::Mult,
            GL_ADD => AccumOp::Add,
            _ => return Err(Error::InvalidEnum),
        })
    }
}

/// C's `(GLshort) f` as Mesa's x86-64 build computes it: truncation to a
/// 32-bit integer (out of range → 0x80000000), then its low 16 bits.
#[inline]
fn to_short(f: f32) -> i16 {
    if f.abs() < 2_147_483_648.0 {
        f as i32 as i16
    } else {
        0
    }
}

/// Mesa's FLOAT_TO_SHORT, used for the clear value.
#[inline]
fn float_to_short(f: f32) -> i16 {
    (((65535.0f32 * f) as i32 - 1) / 2) as i16
}

impl Context {
    /// glClearAccum: the values are clamped to [−1, 1].
    pub fn clear_accum(&mut self, r: f32, g: f32, b: f32, a: f32) -> GlResult {
        compile!(self, |c| c.clear_accum(r, g, b, a));
        self.outside_begin_end()?;
        self.st.accum_clear = [r, g, b, a].map(|x| x.clamp(-1.0, 1.0));
        Ok(())
    }

    /// The pixels glAccum and the accumulation clear touch: the
    /// framebuffer ∩ scissor, GL window coordinates (x0, y0, x1, y1).
    fn accum_rect(&self) -> (i32, i32, i32, i32) {
        let r = self.draw_rect(false);
        let h = self.fb.height;
        (r.x0, h - r.y1, r.x1, h - r.y0)
    }

    /// The accumulation part of glClear (honours the scissor box); no
    /// effect without an accumulation buffer.
    pub(crate) fn clear_accum_buffer(&mut self) {
        if !self.accum.exists() {
            return;
        }
        let v = self.st.accum_clear.map(float_to_short);
        let (x0, y0, x1, y1) = self.accum_rect();
        let w = self.accum.width;
        for y in y0..y1 {
            for x in x0..x1 {
                self.accum.data[(y * w + x) as usize] = v;
            }
        }
    }

    /// glAccum (§4.2.4). GL_INVALID_ENUM for an unknown operation, then
    /// GL_INVALID_OPERATION without an accumulation buffer.
    pub fn accum(&mut self, op: AccumOp, value: f32) -> GlResult {
        compile!(self, |c| c.accum(op, value));
        self.outside_begin_end()?;
        if !self.accum.exists() {
            return Err(Error::InvalidOperation);
        }
        let (x0, y0, x1, y1) = self.accum_rect();
        if x0 >= x1 || y0 >= y1 {
            return Ok(());
        }
        let w = self.accum.width;
        match op {
            AccumOp::Add => {
                let incr = to_short(value * 32767.0);
                self.for_accum(x0, y0, x1, y1, |a| {
                    *a = a.map(|v| v.wrapping_add(incr));
                });
            }
            AccumOp::Mult => {
                self.for_accum(x0, y0, x1, y1, |a| {
                    *a = a.map(|v| to_short(v as f32 * value));
                });
            }
            AccumOp::Accum | AccumOp::Load => {
                if self.st.pixel_rect.read_buffer == GL_NONE {
                    return Ok(());
                }
                self.flush_scene();
                let (vw, vh) = (x1 - x0, y1 - y0);
                let c = self.gather(x0, y0, vw, vh, |t, i| unpack_rgba(t.color[i]));
                let scale = value * 32767.0;
                let load = op == AccumOp::Load;
                for y in 0..vh {
                    for x in 0..vw {
                        let src = c[(y * vw + x) as usize];
                        let a = &mut self.accum.data[((y0 + y) * w + x0 + x) as usize];
                        for k in 0..4 {
                            let v = to_short(src[k] as f32 * (1.0 / 255.0) * scale);
                            a[k] = if load { v } else { a[k].wrapping_add(v) };
                        }
                    }
                }
            }
            AccumOp::Return => {
                let mask = self.frag_state().color_mask;
                if mask == 0 {
                    return Ok(());
                }
                self.flush_scene();
                let scale = value / 32767.0;
                let fb_h = self.fb.height;
                let accum = &self.accum;
                self.fb
                    .for_each_span(x0, fb_h - y1, x1 - x0, y1 - y0, |tile, row, sx, n, i| {
                        let y = fb_h - 1 - row;
                        for k in 0..n {
                            let a = accum.data[(y * w + sx + k) as usize];
                            let c = u32::from_le_bytes(a.map(|v| unorm8(v as f32 * scale)));
                            let p = &mut tile.color[i + k as usize];
                            *p = (c & mask) | (*p & !mask);
                        }
                    });
            }
        }
        Ok(())
    }

    fn for_accum(&mut self, x0: i32, y0: i32, x1: i32, y1: i32, f: impl Fn(&mut [i16; 4])) {
        let w = self.accum.width;
        for y in y0..y1 {
            let row = &mut self.accum.data[(y * w + x0) as usize..(y * w + x1) as usize];
            row.iter_mut().for_each(&f);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn mesa_short_conversions() {
        assert_eq!(float_to_short(1.0), 32767);
        assert_eq!(float_to_short(0.5), 16383);
        assert_eq!(float_to_short(-1.0), -32768);
        assert_eq!(float_to_short(0.0), 0);
        // 1.5 · 32767 wraps to a negative value, as in Mesa.
        assert_eq!(to_short(49150.5), -16386);
        assert_eq!(to_short(f32::NAN), 0);
        assert_eq!(to_short(1e20), 0);
    }
}
