//! Per-fragment operations (GL 1.5 §4.1) in the spec's order, on 8-bit
//! colours, as llvmpipe does them (FINDINGS §5): the immutable snapshot of
//! the state they need, and the operations themselves.

use super::setup::Varyings;
use crate::enums::{BlendFactor, CompareFunc};

/// The state per-fragment operations need; captured when a primitive is
/// binned, immutable while tiles are rasterized.
#[derive(Clone, Debug, PartialEq)]
pub struct FragState {
    /// Depth test enabled *and* a depth buffer present.
    pub depth_test: bool,
    pub depth_func: CompareFunc,
    pub depth_write: bool,
    /// Colour write mask as a byte mask over the packed RGBA word.
    pub color_mask: u32,
    pub blend: Option<Blend>,
    /// The attributes primitives interpolate; `color_sum`: the secondary
    /// colour is added to the primary (§3.9).
    pub varyings: Varyings,
    /// The textured units (None: untextured).
    pub tex: Option<crate::texture::StagesRef>,
    /// Fog (§3.10), when enabled.
    pub fog: Option<Fog>,
    /// The stencil test (§4.1.5), when enabled and a stencil buffer exists.
    pub stencil: Option<StencilState>,
    /// GL_COLOR_LOGIC_OP: replaces blending when enabled (§4.1.10).
    pub logic_op: Option<LogicOp>,
    /// The alpha test (§4.1.4): function and reference, when enabled;
    /// the reference already converted to 8 bits.
    pub alpha_test: Option<(CompareFunc, u8)>,
    /// The active occlusion query's counter (§4.1.7): every fragment that
    /// passes the tests before blending adds one. None: no query active.
    pub samples: Option<crate::query::SampleCounter>,
    /// The polygon stipple (§3.5.2), when enabled: filled triangles only.
    pub stipple: Option<super::stipple::StippleMask>,
}

/// Fog equations (§3.10).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FogMode {
    Linear,
    Exp,
    Exp2,
}

/// The fog state fragments need.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Fog {
    pub mode: FogMode,
    pub density: f32,
    pub start: f32,
    pub end: f32,
    pub color: [f32; 4],
}

impl Fog {
    /// C = f·Cr + (1 − f)·Cf on RGB, alpha unchanged, with f of equation
    /// 3.26–3.28 clamped to [0,1]; evaluated per fragment from the
    /// interpolated distance, in float (FINDINGS §7).
    #[inline(always)]
    pub fn apply(&self, c: [f32; 4], z: f32) -> [f32; 4] {
        let f = match self.mode {
            FogMode::Linear => (self.end - z) / (self.end - self.start),
            FogMode::Exp => (-self.density * z).exp(),
            FogMode::Exp2 => {
                let dz = self.density * z;
                (-(dz * dz)).exp()
            }
        };
        let f = if f.is_nan() { 1.0 } else { f.clamp(0.0, 1.0) };
        let g = 1.0 - f;
        [
            f * c[0] + g * self.color[0],
            f * c[1] + g * self.color[1],
            f * c[2] + g * self.color[2],
            c[3],
        ]
    }
}

/// A fragment's final colour from its attributes (`a(k)`: slot k of
/// `setup::slot`): primary RGBA plus, with the colour sum, secondary RGB
/// (§3.9), then fog at distance z (§3.10), in float, converted once as
/// llvmpipe's fragment shader does.
#[inline(always)]
pub fn fragment_color(a: impl Fn(usize) -> f32, sum: bool, fog: Option<(&Fog, f32)>) -> [u8; 4] {
    use super::setup::slot;
    let mut c = [0, 1, 2, 3].map(|k| a(slot::COLOR + k));
    if sum {
        for (k, ck) in c.iter_mut().take(3).enumerate() {
            *ck += a(slot::SECONDARY + k);
        }
    }
    if let Some((f, z)) = fog {
        c = f.apply(c, z);
    }
    c.map(crate::math::unorm8)
}

/// `x·y/255` as llvmpipe's 8-bit blend computes it: `(t + (t >> 8) + 128) >> 8`
/// with t = x·y (FINDINGS §5.1: 16 777 216 of 16 777 216 cases).
#[inline]
pub fn mul8(x: u32, y: u32) -> u32 {
    let t = x * y;
    (t + (t >> 8) + 128) >> 8
}

/// Stencil operations (glStencilOp).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum StencilOp {
    Keep,
    Zero,
    Replace,
    Incr,
    Decr,
    Invert,
    IncrWrap,
    DecrWrap,
}

impl StencilOp {
    pub fn from_gl(v: u32) -> Option<Self> {
        use crate::gl::*;
        Some(match v {
            GL_KEEP => StencilOp::Keep,
            GL_ZERO => StencilOp::Zero,
            GL_REPLACE => StencilOp::Replace,
            GL_INCR => StencilOp::Incr,
            GL_DECR => StencilOp::Decr,
            GL_INVERT => StencilOp::Invert,
            GL_INCR_WRAP => StencilOp::IncrWrap,
            GL_DECR_WRAP => StencilOp::DecrWrap,
            _ => return None,
        })
    }

    pub fn gl(self) -> u32 {
        use crate::gl::*;
        match self {
            StencilOp::Keep => GL_KEEP,
            StencilOp::Zero => GL_ZERO,
            StencilOp::Replace => GL_REPLACE,
            StencilOp::Incr => GL_INCR,
            StencilOp::Decr => GL_DECR,
            StencilOp::Invert => GL_INVERT,
            StencilOp::IncrWrap => GL_INCR_WRAP,
            StencilOp::DecrWrap => GL_DECR_WRAP,
        }
    }

    /// The new stencil value (8 bits): INCR/DECR saturate, the _WRAP forms
    /// wrap (§4.1.5).
    #[inline]
    pub fn apply(self, v: u8, reference: u8) -> u8 {
        match self {
            StencilOp::Keep => v,
            StencilOp::Zero => 0,
            StencilOp::Replace => reference,
            StencilOp::Incr => v.saturating_add(1),
            StencilOp::Decr => v.saturating_sub(1),
            StencilOp::Invert => !v,
            StencilOp::IncrWrap => v.wrapping_add(1),
            StencilOp::DecrWrap => v.wrapping_sub(1),
        }
    }
}

/// The stencil state fragments need (8-bit buffer).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct StencilState {
    pub func: CompareFunc,
    /// The reference clamped to [0, 255].
    pub reference: u8,
    pub value_mask: u8,
    pub write_mask: u8,
    /// Stencil fail, depth fail, depth pass.
    pub ops: [StencilOp; 3],
}

/// The sixteen logic operations (GL 1.5 §4.1.10, table 4.4).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LogicOp {
    Clear,
    And,
    AndReverse,
    Copy,
    AndInverted,
    Noop,
    Xor,
    Or,
    Nor,
    Equiv,
    Invert,
    OrReverse,
    CopyInverted,
    OrInverted,
    Nand,
    Set,
}

impl LogicOp {
    /// GL_CLEAR (0x1500) … GL_SET (0x150F) in table 4.4's order.
    pub fn from_gl(v: u32) -> Option<Self> {
        use LogicOp::*;
        const ALL: [LogicOp; 16] = [
            Clear,
            And,
            AndReverse,
            Copy,
            AndInverted,
            Noop,
            Xor,
            Or,
            Nor,
            Equiv,
            Invert,
            OrReverse,
            CopyInverted,
            OrInverted,
            Nand,
            Set,
        ];
        ALL.get(v.checked_sub(crate::gl::GL_CLEAR)? as usize)
            .copied()
    }

    pub fn gl(self) -> u32 {
        crate::gl::GL_CLEAR + self as u32
    }

    /// s op d, bitwise.
    #[inline]
    pub fn apply(self, s: u32, d: u32) -> u32 {
        use LogicOp::*;
        match self {
            Clear => 0,
            And => s & d,
            AndReverse => s & !d,
            Copy => s,
            AndInverted => !s & d,
            Noop => d,
            Xor => s ^ d,
            Or => s | d,
            Nor => !(s | d),
            Equiv => !(s ^ d),
            Invert => !d,
            OrReverse => s | !d,
            CopyInverted => !s,
            OrInverted => !s | d,
            Nand => !(s & d),
            Set => !0,
        }
    }
}

/// Blend equations (GL 1.4 §4.1.8, glBlendEquation).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BlendEq {
    Add,
    Subtract,
    ReverseSubtract,
    Min,
    Max,
}

/// The blending state fragments need: factors for RGB and alpha
/// (glBlendFuncSeparate), equation, constant colour in 8 bits.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Blend {
    pub src_rgb: BlendFactor,
    pub dst_rgb: BlendFactor,
    pub src_a: BlendFactor,
    pub dst_a: BlendFactor,
    pub eq: BlendEq,
    pub color: [u8; 4],
}

#[inline]
fn factor(f: BlendFactor, s: [u8; 4], d: [u8; 4], c: [u8; 4], ch: usize) -> u32 {
    let (sc, dc, sa, da) = (s[ch] as u32, d[ch] as u32, s[3] as u32, d[3] as u32);
    match f {
        BlendFactor::Zero => 0,
        BlendFactor::One => 255,
        BlendFactor::SrcColor => sc,
        BlendFactor::OneMinusSrcColor => 255 - sc,
        BlendFactor::DstColor => dc,
        BlendFactor::OneMinusDstColor => 255 - dc,
        BlendFactor::SrcAlpha => sa,
        BlendFactor::OneMinusSrcAlpha => 255 - sa,
        BlendFactor::DstAlpha => da,
        BlendFactor::OneMinusDstAlpha => 255 - da,
        BlendFactor::SrcAlphaSaturate => {
            if ch == 3 {
                255
            } else {
                sa.min(255 - da)
            }
        }
        BlendFactor::ConstantColor => c[ch] as u32,
        BlendFactor::OneMinusConstantColor => 255 - c[ch] as u32,
        BlendFactor::ConstantAlpha => c[3] as u32,
        BlendFactor::OneMinusConstantAlpha => 255 - c[3] as u32,
    }
}

#[inline]
fn term(x: u32, f: u32) -> u32 {
    match f {
        0 => 0,
        255 => x,
        _ => mul8(x, f),
    }
}

/// Blending of `s` over `d` (GL 1.5 §4.1.8) in llvmpipe's 8-bit
/// arithmetic: each term `mul8`'d, then the equation, saturating; MIN and
/// MAX ignore the factors.
#[inline]
pub fn blend(b: &Blend, s: [u8; 4], d: [u8; 4]) -> [u8; 4] {
    let mut o = [0u8; 4];
    for ch in 0..4 {
        let (sf, df) = if ch == 3 {
            (b.src_a, b.dst_a)
        } else {
            (b.src_rgb, b.dst_rgb)
        };
        let (sv, dv) = (s[ch] as u32, d[ch] as u32);
        let ts = || term(sv, factor(sf, s, d, b.color, ch));
        let td = || term(dv, factor(df, s, d, b.color, ch));
        let v = match b.eq {
            BlendEq::Add => (ts() + td()).min(255),
            BlendEq::Subtract => ts().saturating_sub(td()),
            BlendEq::ReverseSubtract => td().saturating_sub(ts()),
            BlendEq::Min => sv.min(dv),
            BlendEq::Max => sv.max(dv),
        };
        o[ch] = v as u8;
    }
    o
}

impl FragState {
    /// The depth test of one fragment at tile index `i` (GL 1.5 §4.1.5),
    /// with the depth write when it passes. `z` is the quantized depth.
    /// Runs before the colour is computed: a failing fragment has no other
    /// effect, so its colour is never needed.
    ///
    /// With the stencil test on, it comes first, and its operations run
    /// with the depth result (§4.1.5–4.1.6).
    #[inline(always)]
    pub fn depth_pass(&self, depth: &mut [u32], stencil: &mut [u8], i: usize, z: u32) -> bool {
        if let Some(s) = &self.stencil {
            return self.stencil_depth(s, depth, stencil, i, z);
        }
        self.depth_only_pass(depth, i, z)
    }

    /// An untextured fragment's colour from its attributes `a` and fog
    /// distance (see [`fragment_color`]).
    #[inline(always)]
    pub fn shade_color(&self, a: impl Fn(usize) -> f32, fog_z: f32) -> [u8; 4] {
        fragment_color(
            a,
            self.varyings.color_sum,
            self.fog.as_ref().map(|f| (f, fog_z)),
        )
    }

    /// The depth test alone (no stencil test), for the hot loop.
    #[inline(always)]
    pub fn depth_only_pass(&self, depth: &mut [u32], i: usize, z: u32) -> bool {
        if self.depth_test {
            let d = depth[i];
            if !self.depth_func.test(z, d) {
                return false;
            }
            if self.depth_write {
                depth[i] = z;
            }
        }
        true
    }

    #[inline(never)]
    fn stencil_depth(
        &self,
        s: &StencilState,
        depth: &mut [u32],
        stencil: &mut [u8],
        i: usize,
        z: u32,
    ) -> bool {
        let v = stencil[i];
        let write = |stencil: &mut [u8], op: StencilOp| {
            let n = op.apply(v, s.reference);
            stencil[i] = (n & s.write_mask) | (v & !s.write_mask);
        };
        if !s.func.test(s.reference & s.value_mask, v & s.value_mask) {
            write(stencil, s.ops[0]);
            return false;
        }
        let dpass = !self.depth_test || self.depth_func.test(z, depth[i]);
        if !dpass {
            write(stencil, s.ops[1]);
            return false;
        }
        write(stencil, s.ops[2]);
        if self.depth_test && self.depth_write {
            depth[i] = z;
        }
        true
    }

    /// Blending and the masked colour write of a fragment that passed
    /// (counted by an active occlusion query, whatever the colour mask).
    #[inline(always)]
    pub fn write_color(&self, color: &mut [u32], i: usize, rgba: [u8; 4]) {
        if let Some(q) = &self.samples {
            q.add(1, color);
        }
        let dst = color[i];
        let s = u32::from_le_bytes(rgba);
        let src = match (self.logic_op, self.blend) {
            (Some(op), _) => op.apply(s, dst),
            (None, None) => s,
            (None, Some(b)) => u32::from_le_bytes(blend(&b, rgba, dst.to_le_bytes())),
        };
        color[i] = (src & self.color_mask) | (dst & !self.color_mask);
    }

    /// The alpha test on the fragment's alpha, at 8 bits with the
    /// reference rounded as a colour is — as llvmpipe does it (measured:
    /// alpha 128 fails GL_GREATER 0.5, since 0.5 rounds to 128).
    #[inline(always)]
    pub fn alpha_pass(&self, rgba: [u8; 4]) -> bool {
        match self.alpha_test {
            None => true,
            Some((f, r)) => f.test(rgba[3], r),
        }
    }

    /// The per-fragment operations after the colour of a fragment whose
    /// depth test already ran, unless the alpha test is on: then the
    /// alpha test, and the depth test after it (§4.1).
    #[inline(always)]
    pub fn finish(
        &self,
        color: &mut [u32],
        depth: &mut [u32],
        stencil: &mut [u8],
        i: usize,
        z: u32,
        rgba: [u8; 4],
    ) {
        if self.alpha_test.is_some()
            && !(self.alpha_pass(rgba) && self.depth_pass(depth, stencil, i, z))
        {
            return;
        }
        self.write_color(color, i, rgba);
    }

    /// All per-fragment operations of one fragment (§4.1 order: alpha
    /// test, depth test, blending, masking).
    #[inline(always)]
    pub fn apply(
        &self,
        color: &mut [u32],
        depth: &mut [u32],
        stencil: &mut [u8],
        i: usize,
        z: u32,
        rgba: [u8; 4],
    ) {
        if self.alpha_pass(rgba) && self.depth_pass(depth, stencil, i, z) {
            self.write_color(color, i, rgba);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn add(s: BlendFactor, d: BlendFactor) -> Blend {
        Blend {
            src_rgb: s,
            dst_rgb: d,
            src_a: s,
            dst_a: d,
            eq: BlendEq::Add,
            color: [0; 4],
        }
    }

    #[test]
    fn mul8_examples_from_findings() {
        // s = 0..5, d = 191, a = 2 → 189 with SRC_ALPHA, ONE_MINUS_SRC_ALPHA.
        for s in 0..=5u8 {
            let b = add(BlendFactor::SrcAlpha, BlendFactor::OneMinusSrcAlpha);
            let o = blend(&b, [s, 0, 0, 2], [191, 0, 0, 0]);
            assert_eq!(o[0], 189);
        }
        assert_eq!(mul8(255, 255), 255);
        for x in 0..=255 {
            assert_eq!(mul8(x, 255), x);
        }
    }

    #[test]
    fn additive_saturates() {
        let b = add(BlendFactor::One, BlendFactor::One);
        let o = blend(&b, [200, 10, 0, 255], [100, 10, 0, 0]);
        assert_eq!(o, [255, 20, 0, 255]);
    }
}
