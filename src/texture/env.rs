//! Texture environments and texture functions (GL 1.5 §3.8.13): the
//! per-unit state set by glTexEnv (targets GL_TEXTURE_ENV and
//! GL_TEXTURE_FILTER_CONTROL), its queries, and the texture function that
//! combines a fragment's colour with the unit's texel (tables 3.21–3.26).
//!
//! Colours are floats on [0, 1]; a multitexture pipeline keeps them in
//! float from stage to stage and converts to 8 bits (`math::unorm8`) only
//! at the end, as llvmpipe's fixed-function fragment shader does
//! (FINDINGS §5.3; the probe `harness/c-tests/probes/texenv_probe.c`).
//!
//! The classic modes (REPLACE … ADD) compute exactly the terms Mesa's
//! `calculate_derived_texenv` restates them as combiner set-ups, in the
//! same operand order, so the float results round as Mesa's do.

use super::format::BaseFormat;
use crate::error::{Error, GlResult};
use crate::gl::*;
use crate::GetKind;

/// GL_TEXTURE_ENV_MODE (§3.8.13).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum EnvMode {
    Replace,
    Modulate,
    Decal,
    Blend,
    Add,
    Combine,
}

impl EnvMode {
    pub fn gl(self) -> u32 {
        match self {
            EnvMode::Replace => GL_REPLACE,
            EnvMode::Modulate => GL_MODULATE,
            EnvMode::Decal => GL_DECAL,
            EnvMode::Blend => GL_BLEND,
            EnvMode::Add => GL_ADD,
            EnvMode::Combine => GL_COMBINE,
        }
    }
    pub fn from_gl(v: u32) -> Option<Self> {
        Some(match v {
            GL_REPLACE => EnvMode::Replace,
            GL_MODULATE => EnvMode::Modulate,
            GL_DECAL => EnvMode::Decal,
            GL_BLEND => EnvMode::Blend,
            GL_ADD => EnvMode::Add,
            GL_COMBINE => EnvMode::Combine,
            _ => return None,
        })
    }
}

/// GL_COMBINE_RGB / GL_COMBINE_ALPHA functions (table 3.24). The DOT3
/// functions are valid for GL_COMBINE_RGB only.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum CombineFn {
    Replace,
    Modulate,
    Add,
    AddSigned,
    Interpolate,
    Subtract,
    Dot3Rgb,
    Dot3Rgba,
}

impl CombineFn {
    pub fn gl(self) -> u32 {
        match self {
            CombineFn::Replace => GL_REPLACE,
            CombineFn::Modulate => GL_MODULATE,
            CombineFn::Add => GL_ADD,
            CombineFn::AddSigned => GL_ADD_SIGNED,
            CombineFn::Interpolate => GL_INTERPOLATE,
            CombineFn::Subtract => GL_SUBTRACT,
            CombineFn::Dot3Rgb => GL_DOT3_RGB,
            CombineFn::Dot3Rgba => GL_DOT3_RGBA,
        }
    }
    /// `rgb`: whether the DOT3 functions are allowed (GL_COMBINE_RGB).
    pub fn from_gl(v: u32, rgb: bool) -> Option<Self> {
        Some(match v {
            GL_REPLACE => CombineFn::Replace,
            GL_MODULATE => CombineFn::Modulate,
            GL_ADD => CombineFn::Add,
            GL_ADD_SIGNED => CombineFn::AddSigned,
            GL_INTERPOLATE => CombineFn::Interpolate,
            GL_SUBTRACT => CombineFn::Subtract,
            GL_DOT3_RGB if rgb => CombineFn::Dot3Rgb,
            GL_DOT3_RGBA if rgb => CombineFn::Dot3Rgba,
            _ => return None,
        })
    }
    /// How many of Arg0..Arg2 the function reads.
    fn args(self) -> usize {
        match self {
            CombineFn::Replace => 1,
            CombineFn::Interpolate => 3,
            _ => 2,
        }
    }
}

/// GL_SOURCEn_RGB / GL_SOURCEn_ALPHA (tables 3.25, 3.26).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Source {
    /// This unit's texel.
    Texture,
    /// GL_TEXTUREn: unit n's texel (the GL 1.4 crossbar).
    TextureUnit(u8),
    Constant,
    PrimaryColor,
    Previous,
}

impl Source {
    pub fn gl(self) -> u32 {
        match self {
            Source::Texture => GL_TEXTURE,
            Source::TextureUnit(n) => GL_TEXTURE0 + n as u32,
            Source::Constant => GL_CONSTANT,
            Source::PrimaryColor => GL_PRIMARY_COLOR,
            Source::Previous => GL_PREVIOUS,
        }
    }
    /// GL_TEXTUREn is valid for n < `units`.
    pub fn from_gl(v: u32, units: usize) -> Option<Self> {
        Some(match v {
            GL_TEXTURE => Source::Texture,
            GL_CONSTANT => Source::Constant,
            GL_PRIMARY_COLOR => Source::PrimaryColor,
            GL_PREVIOUS => Source::Previous,
            _ if v >= GL_TEXTURE0 && ((v - GL_TEXTURE0) as usize) < units.min(32) => {
                Source::TextureUnit((v - GL_TEXTURE0) as u8)
            }
            _ => return None,
        })
    }
}

/// GL_OPERANDn_RGB / GL_OPERANDn_ALPHA (tables 3.25, 3.26); the alpha
/// operands are SRC_ALPHA and ONE_MINUS_SRC_ALPHA only.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Operand {
    SrcColor,
    OneMinusSrcColor,
    SrcAlpha,
    OneMinusSrcAlpha,
}

impl Operand {
    pub fn gl(self) -> u32 {
        match self {
            Operand::SrcColor => GL_SRC_COLOR,
            Operand::OneMinusSrcColor => GL_ONE_MINUS_SRC_COLOR,
            Operand::SrcAlpha => GL_SRC_ALPHA,
            Operand::OneMinusSrcAlpha => GL_ONE_MINUS_SRC_ALPHA,
        }
    }
    /// `rgb`: whether the colour operands are allowed (GL_OPERANDn_RGB).
    pub fn from_gl(v: u32, rgb: bool) -> Option<Self> {
        Some(match v {
            GL_SRC_COLOR if rgb => Operand::SrcColor,
            GL_ONE_MINUS_SRC_COLOR if rgb => Operand::OneMinusSrcColor,
            GL_SRC_ALPHA => Operand::SrcAlpha,
            GL_ONE_MINUS_SRC_ALPHA => Operand::OneMinusSrcAlpha,
            _ => return None,
        })
    }
}

/// The texture environment of one texture unit (GL 1.5 state table 6.21
/// "Texture Environment and Generation", §3.8.13 for the initial values).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TexEnv {
    pub mode: EnvMode,
    /// GL_TEXTURE_ENV_COLOR, clamped to [0, 1] when specified.
    pub color: [f32; 4],
    pub combine_rgb: CombineFn,
    pub combine_alpha: CombineFn,
    pub src_rgb: [Source; 3],
    pub src_alpha: [Source; 3],
    pub op_rgb: [Operand; 3],
    pub op_alpha: [Operand; 3],
    /// 1, 2 or 4.
    pub rgb_scale: f32,
    /// 1, 2 or 4.
    pub alpha_scale: f32,
    /// GL_TEXTURE_FILTER_CONTROL's GL_TEXTURE_LOD_BIAS (§3.8.8), unclamped.
    pub lod_bias: f32,
}

impl Default for TexEnv {
    fn default() -> Self {
        TexEnv {
            mode: EnvMode::Modulate,
            color: [0.0; 4],
            combine_rgb: CombineFn::Modulate,
            combine_alpha: CombineFn::Modulate,
            src_rgb: [Source::Texture, Source::Previous, Source::Constant],
            src_alpha: [Source::Texture, Source::Previous, Source::Constant],
            op_rgb: [Operand::SrcColor, Operand::SrcColor, Operand::SrcAlpha],
            op_alpha: [Operand::SrcAlpha; 3],
            rgb_scale: 1.0,
            alpha_scale: 1.0,
            lod_bias: 0.0,
        }
    }
}

/// Which argument slot a `GL_SOURCEn_*` / `GL_OPERANDn_*` pname names.
#[derive(Clone, Copy)]
enum ArgParam {
    SrcRgb(usize),
    SrcAlpha(usize),
    OpRgb(usize),
    OpAlpha(usize),
}

fn arg_param(pname: u32) -> Option<ArgParam> {
    let idx = |base: u32| (pname >= base && pname < base + 3).then(|| (pname - base) as usize);
    if let Some(i) = idx(GL_SOURCE0_RGB) {
        Some(ArgParam::SrcRgb(i))
    } else if let Some(i) = idx(GL_SOURCE0_ALPHA) {
        Some(ArgParam::SrcAlpha(i))
    } else if let Some(i) = idx(GL_OPERAND0_RGB) {
        Some(ArgParam::OpRgb(i))
    } else {
        idx(GL_OPERAND0_ALPHA).map(ArgParam::OpAlpha)
    }
}

/// An enum passed through the float form of glTexEnv (Mesa: `(GLenum)(GLint)v`).
fn enum_of(v: f32) -> u32 {
    v as i32 as u32
}

/// GL_RGB_SCALE / GL_ALPHA_SCALE: exactly 1, 2 or 4, else GL_INVALID_VALUE.
fn scale_of(v: f32) -> GlResult<f32> {
    if v == 1.0 || v == 2.0 || v == 4.0 {
        Ok(v)
    } else {
        Err(Error::InvalidValue)
    }
}

impl TexEnv {
    /// glTexEnv{if}[v] for this unit. `params` holds one value (an enum as a
    /// float, or a scale/bias) or, for GL_TEXTURE_ENV_COLOR, four colour
    /// components (the caller converts integer colours per table 2.9).
    /// `units` is the number of texture units (GL_TEXTUREn sources need
    /// n < units). Errors per the glTexEnv reference page: GL_INVALID_ENUM
    /// for a bad target, pname or enum value (and for GL_TEXTURE_ENV_COLOR
    /// with fewer than four values: the scalar forms do not accept it),
    /// GL_INVALID_VALUE for a scale other than 1, 2, 4. Nothing changes on
    /// error.
    pub fn set(&mut self, target: u32, pname: u32, params: &[f32], units: usize) -> GlResult {
        let p0 = *params.first().ok_or(Error::InvalidValue)?;
        match target {
            GL_TEXTURE_FILTER_CONTROL if pname == GL_TEXTURE_LOD_BIAS => {
                self.lod_bias = p0;
                Ok(())
            }
            GL_TEXTURE_ENV => self.set_env(pname, params, p0, units),
            _ => Err(Error::InvalidEnum),
        }
    }

    fn set_env(&mut self, pname: u32, params: &[f32], p0: f32, units: usize) -> GlResult {
        let e = enum_of(p0);
        match pname {
            GL_TEXTURE_ENV_MODE => self.mode = EnvMode::from_gl(e).ok_or(Error::InvalidEnum)?,
            GL_TEXTURE_ENV_COLOR => {
                let c = params.get(..4).ok_or(Error::InvalidEnum)?;
                // §3.8.13: clamped to [0, 1] when specified (NaN → 0).
                self.color = std::array::from_fn(|i| {
                    if c[i].is_nan() {
                        0.0
                    } else {
                        c[i].clamp(0.0, 1.0)
                    }
                });
            }
            GL_COMBINE_RGB => {
                self.combine_rgb = CombineFn::from_gl(e, true).ok_or(Error::InvalidEnum)?
            }
            GL_COMBINE_ALPHA => {
                self.combine_alpha = CombineFn::from_gl(e, false).ok_or(Error::InvalidEnum)?
            }
            GL_RGB_SCALE => self.rgb_scale = scale_of(p0)?,
            GL_ALPHA_SCALE => self.alpha_scale = scale_of(p0)?,
            _ => {
                let bad = Error::InvalidEnum;
                match arg_param(pname).ok_or(bad)? {
                    ArgParam::SrcRgb(i) => {
                        self.src_rgb[i] = Source::from_gl(e, units).ok_or(bad)?
                    }
                    ArgParam::SrcAlpha(i) => {
                        self.src_alpha[i] = Source::from_gl(e, units).ok_or(bad)?
                    }
                    ArgParam::OpRgb(i) => self.op_rgb[i] = Operand::from_gl(e, true).ok_or(bad)?,
                    ArgParam::OpAlpha(i) => {
                        self.op_alpha[i] = Operand::from_gl(e, false).ok_or(bad)?
                    }
                }
            }
        }
        Ok(())
    }

    /// glGetTexEnv{if}v: the value(s) and how integer queries convert them
    /// (GL_TEXTURE_ENV_COLOR maps linearly to the integer range). Errors
    /// per the glGetTexEnv reference page: GL_INVALID_ENUM for a bad target
    /// or pname.
    pub fn get(&self, target: u32, pname: u32) -> GlResult<(GetKind, Vec<f64>)> {
        let en = |v: u32| Ok((GetKind::Enum, vec![v as f64]));
        let fl = |v: f32| Ok((GetKind::Float, vec![v as f64]));
        match (target, pname) {
            (GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS) => fl(self.lod_bias),
            (GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE) => en(self.mode.gl()),
            (GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR) => Ok((
                GetKind::Normalized,
                self.color.iter().map(|&c| c as f64).collect(),
            )),
            (GL_TEXTURE_ENV, GL_COMBINE_RGB) => en(self.combine_rgb.gl()),
            (GL_TEXTURE_ENV, GL_COMBINE_ALPHA) => en(self.combine_alpha.gl()),
            (GL_TEXTURE_ENV, GL_RGB_SCALE) => fl(self.rgb_scale),
            (GL_TEXTURE_ENV, GL_ALPHA_SCALE) => fl(self.alpha_scale),
            (GL_TEXTURE_ENV, _) => match arg_param(pname).ok_or(Error::InvalidEnum)? {
                ArgParam::SrcRgb(i) => en(self.src_rgb[i].gl()),
                ArgParam::SrcAlpha(i) => en(self.src_alpha[i].gl()),
                ArgParam::OpRgb(i) => en(self.op_rgb[i].gl()),
                ArgParam::OpAlpha(i) => en(self.op_alpha[i].gl()),
            },
            _ => Err(Error::InvalidEnum),
        }
    }

    /// The texture function of this unit (tables 3.22–3.26): the colour the
    /// unit passes on. Call it only for an enabled unit with a complete
    /// texture (§3.8.15: a disabled unit passes the previous colour on
    /// unchanged).
    ///
    /// * `base`: the base format of the texture. For a depth texture the
    ///   caller passes the format GL_DEPTH_TEXTURE_MODE selects (LUMINANCE,
    ///   INTENSITY or ALPHA) with the depth result in `ct` laid out like
    ///   that format's texels (§3.8.14); `BaseFormat::Depth` itself is
    ///   treated as LUMINANCE, the initial depth texture mode.
    /// * `cf`: the fragment's primary colour (GL_PRIMARY_COLOR).
    /// * `cp`: the previous unit's result, `cf` for unit 0 (GL_PREVIOUS;
    ///   the classic modes' "Cf" is this colour, see figure 3.11).
    /// * `ct`: this unit's filtered texel as `BaseFormat::texel` lays it out
    ///   (Cs, As of table 3.21). To match llvmpipe an 8-bit texel k must
    ///   arrive as `k as f32 * (1.0 / 255.0)` (gallivm's unorm8 → float),
    ///   not `k as f32 / 255.0`: the two differ for 126 of the 256 values
    ///   and the probe's BLEND, INTERPOLATE and ADD_SIGNED results see it.
    ///   Textures llvmpipe filters in float (`sample_float`) arrive
    ///   unrounded.
    /// * `crossbar`: every unit's texel and base format, `None` for a unit
    ///   that is disabled or has an incomplete texture; read by GL_TEXTUREn
    ///   sources. The spec leaves a reference to such a unit undefined
    ///   (§3.8.15); softgl reads (0, 0, 0, 0). (Mesa's shader reads a
    ///   register whose red is 0 and whose other components are left
    ///   unset: measured, 1 − that register gave 0 in green, blue, alpha.)
    #[inline]
    pub fn apply(
        &self,
        base: BaseFormat,
        cf: [f32; 4],
        cp: [f32; 4],
        ct: [f32; 4],
        crossbar: &[Option<([f32; 4], BaseFormat)>],
    ) -> [f32; 4] {
        match self.mode {
            EnvMode::Replace => replace(base, cp, ct),
            EnvMode::Modulate => modulate(base, cp, ct),
            EnvMode::Decal => decal(base, cp, ct),
            EnvMode::Blend => blend(base, cp, ct, self.color),
            EnvMode::Add => add(base, cp, ct),
            EnvMode::Combine => self.combine(&Inputs {
                cf,
                cp,
                ct,
                cc: self.color,
                crossbar,
            }),
        }
    }

    /// GL_COMBINE (tables 3.24–3.26): RGB and alpha functions, then the
    /// scales, then the clamp to [0, 1].
    fn combine(&self, inp: &Inputs) -> [f32; 4] {
        let rgb = self.combine_rgb;
        let n = rgb.args();
        let a: [[f32; 3]; 3] = std::array::from_fn(|i| {
            if i < n {
                self.arg_rgb(i, inp)
            } else {
                [0.0; 3]
            }
        });
        let (crgb, alpha) = match rgb {
            // The DOT3 scalar goes to every component; for DOT3_RGBA it is
            // the alpha too and COMBINE_ALPHA is ignored (table 3.24).
            CombineFn::Dot3Rgb | CombineFn::Dot3Rgba => {
                let d = dot3(a[0], a[1]);
                let alpha = if rgb == CombineFn::Dot3Rgba {
                    d
                } else {
                    self.combine_alpha_value(inp)
                };
                ([d; 3], alpha)
            }
            _ => (
                std::array::from_fn(|c| func(rgb, a[0][c], a[1][c], a[2][c])),
                self.combine_alpha_value(inp),
            ),
        };
        // Each part has its own scale, also the DOT3_RGBA alpha: ALPHA_SCALE
        // (measured: the probe's COMBINE_DOT3_RGBA_x1_a4 and _x2_a4).
        let s = self.rgb_scale;
        [
            clamp01(crgb[0] * s),
            clamp01(crgb[1] * s),
            clamp01(crgb[2] * s),
            clamp01(alpha * self.alpha_scale),
        ]
    }

    fn combine_alpha_value(&self, inp: &Inputs) -> f32 {
        let f = self.combine_alpha;
        let n = f.args();
        let a: [f32; 3] = std::array::from_fn(|i| if i < n { self.arg_alpha(i, inp) } else { 0.0 });
        func(f, a[0], a[1], a[2])
    }

    /// Argument i of the RGB function (table 3.25).
    fn arg_rgb(&self, i: usize, inp: &Inputs) -> [f32; 3] {
        let c = inp.source(self.src_rgb[i]);
        match self.op_rgb[i] {
            Operand::SrcColor => [c[0], c[1], c[2]],
            Operand::OneMinusSrcColor => [1.0 - c[0], 1.0 - c[1], 1.0 - c[2]],
            Operand::SrcAlpha => [c[3]; 3],
            Operand::OneMinusSrcAlpha => [1.0 - c[3]; 3],
        }
    }

    /// Argument i of the alpha function (table 3.26).
    fn arg_alpha(&self, i: usize, inp: &Inputs) -> f32 {
        let a = inp.source(self.src_alpha[i])[3];
        match self.op_alpha[i] {
            Operand::OneMinusSrcAlpha | Operand::OneMinusSrcColor => 1.0 - a,
            Operand::SrcAlpha | Operand::SrcColor => a,
        }
    }
}

/// What the combiner's sources read.
struct Inputs<'a> {
    cf: [f32; 4],
    cp: [f32; 4],
    ct: [f32; 4],
    cc: [f32; 4],
    crossbar: &'a [Option<([f32; 4], BaseFormat)>],
}

impl Inputs<'_> {
    #[inline]
    fn source(&self, s: Source) -> [f32; 4] {
        match s {
            Source::Texture => self.ct,
            // A disabled or absent unit reads zero (undefined in §3.8.15;
            // Mesa zeroes red only, see `apply`).
            Source::TextureUnit(n) => match self.crossbar.get(n as usize) {
                Some(Some((t, _))) => *t,
                _ => [0.0; 4],
            },
            Source::Constant => self.cc,
            Source::PrimaryColor => self.cf,
            Source::Previous => self.cp,
        }
    }
}

/// The clamp to [0, 1] of §3.8.13 (NaN stays NaN; unorm8 makes it 0).
#[inline]
fn clamp01(x: f32) -> f32 {
    x.clamp(0.0, 1.0)
}

/// One component of a combiner function (table 3.24), operations in the
/// order that reproduces llvmpipe's roundings: ADD_SIGNED =
/// (a0 − 0.5) + a1 (measured: 16 384/16 384 channels of the probe's
/// COMBINE_ADD_SIGNED, where every result is an exact tie before the
/// rounding to 8 bits; (a0 + a1) − 0.5 gets 15 725), INTERPOLATE =
/// a0·a2 + a1·(1 − a2). Unclamped; DOT3 is handled by `dot3`.
#[inline]
fn func(f: CombineFn, a0: f32, a1: f32, a2: f32) -> f32 {
    match f {
        CombineFn::Replace => a0,
        CombineFn::Modulate => a0 * a1,
        CombineFn::Add => a0 + a1,
        CombineFn::AddSigned => (a0 - 0.5) + a1,
        CombineFn::Interpolate => a0 * a2 + a1 * (1.0 - a2),
        CombineFn::Subtract => a0 - a1,
        CombineFn::Dot3Rgb | CombineFn::Dot3Rgba => a0,
    }
}

/// DOT3 (table 3.24): 4·Σ(a−½)(b−½), computed as Mesa's shader does,
/// Σ(2a−1)(2b−1), the products summed b, g, r like every NIR dot product
/// (measured for the vertex DP4 in texgen.rs; the 8-bit results here
/// agree with either order).
#[inline]
fn dot3(a: [f32; 3], b: [f32; 3]) -> f32 {
    let s = |x: f32| x * 2.0 - 1.0;
    (s(a[2]) * s(b[2]) + s(a[1]) * s(b[1])) + s(a[0]) * s(b[0])
}

/// Depth textures reach the texture function as LUMINANCE, INTENSITY or
/// ALPHA (§3.8.14); the caller maps them, LUMINANCE if it did not.
#[inline]
fn effective(base: BaseFormat) -> BaseFormat {
    if base == BaseFormat::Depth {
        BaseFormat::Luminance
    } else {
        base
    }
}

/// Whether the base format has a colour (Cs) / an alpha (As) of its own
/// (table 3.21: ALPHA has no colour; LUMINANCE and RGB have no alpha).
#[inline]
fn has_color(base: BaseFormat) -> bool {
    base != BaseFormat::Alpha
}
#[inline]
fn has_alpha(base: BaseFormat) -> bool {
    !matches!(
        base,
        BaseFormat::Luminance | BaseFormat::Rgb | BaseFormat::Depth
    )
}

/// Table 3.22, REPLACE: Cv = Cs, Av = As where the format has them.
#[inline]
fn replace(base: BaseFormat, cp: [f32; 4], ct: [f32; 4]) -> [f32; 4] {
    let base = effective(base);
    let c = if has_color(base) { ct } else { cp };
    let a = if has_alpha(base) { ct[3] } else { cp[3] };
    [c[0], c[1], c[2], a]
}

/// Table 3.22, MODULATE: Cv = Cs·Cp, Av = As·Ap where the format has them.
#[inline]
fn modulate(base: BaseFormat, cp: [f32; 4], ct: [f32; 4]) -> [f32; 4] {
    let base = effective(base);
    let c = if has_color(base) {
        [ct[0] * cp[0], ct[1] * cp[1], ct[2] * cp[2]]
    } else {
        [cp[0], cp[1], cp[2]]
    };
    let a = if has_alpha(base) {
        ct[3] * cp[3]
    } else {
        cp[3]
    };
    [c[0], c[1], c[2], a]
}

/// Table 3.22, DECAL: RGB Cv = Cs; RGBA Cv = Cs·As + Cp·(1 − As); Av = Ap.
/// Undefined for the other formats; Mesa passes the fragment on unchanged
/// (`calculate_derived_texenv`, measured: DECAL_ALPHA … DECAL_INTENSITY).
#[inline]
fn decal(base: BaseFormat, cp: [f32; 4], ct: [f32; 4]) -> [f32; 4] {
    match base {
        BaseFormat::Rgb => [ct[0], ct[1], ct[2], cp[3]],
        BaseFormat::Rgba => {
            let at = ct[3];
            let l = |c: usize| ct[c] * at + cp[c] * (1.0 - at);
            [l(0), l(1), l(2), cp[3]]
        }
        _ => cp,
    }
}

/// Table 3.23, BLEND: Cv = Cc·Cs + Cp·(1 − Cs) (Mesa's operand order),
/// Av = As·Ap; INTENSITY: Av = Ac·As + Ap·(1 − As).
#[inline]
fn blend(base: BaseFormat, cp: [f32; 4], ct: [f32; 4], cc: [f32; 4]) -> [f32; 4] {
    let base = effective(base);
    let l = |c: usize| cc[c] * ct[c] + cp[c] * (1.0 - ct[c]);
    let c = if has_color(base) {
        [l(0), l(1), l(2)]
    } else {
        [cp[0], cp[1], cp[2]]
    };
    let a = match base {
        BaseFormat::Intensity => l(3),
        _ if has_alpha(base) => ct[3] * cp[3],
        _ => cp[3],
    };
    [c[0], c[1], c[2], a]
}

/// Table 3.23, ADD: Cv = Cs + Cp clamped, Av = As·Ap; INTENSITY:
/// Av = As + Ap clamped.
#[inline]
fn add(base: BaseFormat, cp: [f32; 4], ct: [f32; 4]) -> [f32; 4] {
    let base = effective(base);
    let c = if has_color(base) {
        [
            clamp01(ct[0] + cp[0]),
            clamp01(ct[1] + cp[1]),
            clamp01(ct[2] + cp[2]),
        ]
    } else {
        [cp[0], cp[1], cp[2]]
    };
    let a = match base {
        BaseFormat::Intensity => clamp01(ct[3] + cp[3]),
        _ if has_alpha(base) => ct[3] * cp[3],
        _ => cp[3],
    };
    [c[0], c[1], c[2], a]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::unorm8;

    const UNITS: usize = 8;

    /// glColor4ub → float as Mesa converts it (UBYTE_TO_FLOAT: k / 255).
    fn color_f(k: u8) -> f32 {
        k as f32 / 255.0
    }

    /// An RGBA8 texel as llvmpipe's sampler returns it: k · float(1/255)
    /// (gallivm `lp_build_unsigned_norm_to_float`).
    fn texel_f(k: u8) -> f32 {
        k as f32 * (1.0f32 / 255.0)
    }

    fn bytes(hex: &str) -> [u8; 4] {
        let v = u32::from_str_radix(hex, 16).unwrap();
        v.to_be_bytes()
    }

    fn base_of_gl(v: u32) -> Option<BaseFormat> {
        Some(match v {
            GL_ALPHA => BaseFormat::Alpha,
            GL_LUMINANCE => BaseFormat::Luminance,
            GL_LUMINANCE_ALPHA => BaseFormat::LuminanceAlpha,
            GL_INTENSITY => BaseFormat::Intensity,
            GL_RGB => BaseFormat::Rgb,
            GL_RGBA => BaseFormat::Rgba,
            _ => return None,
        })
    }

    /// One set-up of the probe: two units' environments and base formats
    /// (None = disabled) and the measured vectors.
    struct Setup {
        name: String,
        env: [TexEnv; 2],
        base: [Option<BaseFormat>; 2],
        /// colour, texel unit 0, texel unit 1, result.
        vectors: Vec<[[u8; 4]; 4]>,
    }

    /// Parses the output of harness/c-tests/probes/texenv_probe.c.
    fn parse(text: &str) -> Vec<Setup> {
        let mut out = Vec::new();
        let mut cur: Option<Setup> = None;
        for line in text.lines() {
            let w: Vec<&str> = line.split_whitespace().collect();
            match w.first().copied() {
                Some("cfg") => {
                    cur = Some(Setup {
                        name: w[1].to_string(),
                        env: [TexEnv::default(); 2],
                        base: [None; 2],
                        vectors: Vec::new(),
                    })
                }
                Some("unit") => {
                    let s = cur.as_mut().unwrap();
                    let u: usize = w[1].parse().unwrap();
                    s.base[u] = base_of_gl(u32::from_str_radix(w[2], 16).unwrap());
                }
                Some("env") => {
                    let s = cur.as_mut().unwrap();
                    let u: usize = w[1].parse().unwrap();
                    let target = u32::from_str_radix(w[2], 16).unwrap();
                    let pname = u32::from_str_radix(w[3], 16).unwrap();
                    let v: Vec<f32> = w[4..].iter().map(|x| x.parse().unwrap()).collect();
                    s.env[u].set(target, pname, &v, UNITS).unwrap();
                }
                Some("v") => {
                    let s = cur.as_mut().unwrap();
                    s.vectors
                        .push([bytes(w[1]), bytes(w[2]), bytes(w[3]), bytes(w[4])]);
                }
                Some("end") => out.push(cur.take().unwrap()),
                _ => {}
            }
        }
        out
    }

    /// Runs a set-up's units on one vector the way the pipeline will: float
    /// from stage to stage, unorm8 at the end.
    fn run(s: &Setup, v: &[[u8; 4]; 4]) -> [u8; 4] {
        let cf = v[0].map(color_f);
        let crossbar: Vec<Option<([f32; 4], BaseFormat)>> = (0..2)
            .map(|u| s.base[u].map(|b| (b.texel(v[1 + u].map(texel_f)), b)))
            .collect();
        let mut c = cf;
        for u in 0..2 {
            if let Some((ct, base)) = crossbar[u] {
                c = s.env[u].apply(base, cf, c, ct, &crossbar);
            }
        }
        c.map(unorm8)
    }

    /// Whether softgl's result agrees with Mesa's. A GL_TEXTUREn source on
    /// a disabled unit is undefined (§3.8.15); Mesa's shader then reads a
    /// register of which only x is set to 0 (`load_texture`'s dummy_tex),
    /// the other components are garbage (measured: ONE_MINUS_SRC_COLOR of
    /// it times the primary colour gives (Rf, 0, 0, 0)). Only red is
    /// compared there; softgl reads (0, 0, 0, 0).
    fn agrees(s: &Setup, v: &[[u8; 4]; 4]) -> bool {
        let got = run(s, v);
        if s.name.contains("disabled_unit0") {
            got[0] == v[3][0]
        } else {
            got == v[3]
        }
    }

    /// Checks every vector; returns the set-ups with mismatches.
    fn mismatches(setups: &[Setup]) -> Vec<String> {
        let mut bad = Vec::new();
        for s in setups {
            let n = s.vectors.iter().filter(|v| !agrees(s, v)).count();
            if n > 0 {
                let v = s.vectors.iter().find(|v| !agrees(s, v)).unwrap();
                bad.push(format!(
                    "{}: {n}/{} differ, e.g. colour {:?} texels {:?} {:?}: Mesa {:?}, softgl {:?}",
                    s.name,
                    s.vectors.len(),
                    v[0],
                    v[1],
                    v[2],
                    v[3],
                    run(s, v)
                ));
            }
        }
        bad
    }

    fn get1(e: &TexEnv, target: u32, pname: u32) -> (GetKind, f64) {
        let (k, v) = e.get(target, pname).unwrap();
        assert_eq!(v.len(), 1);
        (k, v[0])
    }

    /// Initial state (§3.8.13; measured on Mesa with glGetTexEnviv too).
    #[test]
    fn initial_state() {
        let e = TexEnv::default();
        let env = |p| get1(&e, GL_TEXTURE_ENV, p);
        assert_eq!(
            env(GL_TEXTURE_ENV_MODE),
            (GetKind::Enum, GL_MODULATE as f64)
        );
        assert_eq!(env(GL_COMBINE_RGB).1, GL_MODULATE as f64);
        assert_eq!(env(GL_COMBINE_ALPHA).1, GL_MODULATE as f64);
        let srcs = [GL_TEXTURE, GL_PREVIOUS, GL_CONSTANT];
        for i in 0..3u32 {
            assert_eq!(env(GL_SOURCE0_RGB + i).1, srcs[i as usize] as f64);
            assert_eq!(env(GL_SOURCE0_ALPHA + i).1, srcs[i as usize] as f64);
            assert_eq!(env(GL_OPERAND0_ALPHA + i).1, GL_SRC_ALPHA as f64);
        }
        assert_eq!(env(GL_OPERAND0_RGB).1, GL_SRC_COLOR as f64);
        assert_eq!(env(GL_OPERAND1_RGB).1, GL_SRC_COLOR as f64);
        assert_eq!(env(GL_OPERAND2_RGB).1, GL_SRC_ALPHA as f64);
        assert_eq!(env(GL_RGB_SCALE), (GetKind::Float, 1.0));
        assert_eq!(env(GL_ALPHA_SCALE), (GetKind::Float, 1.0));
        assert_eq!(
            e.get(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR),
            Ok((GetKind::Normalized, vec![0.0; 4]))
        );
        assert_eq!(
            get1(&e, GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS),
            (GetKind::Float, 0.0)
        );
    }

    #[test]
    fn set_and_get_round_trip() {
        let mut e = TexEnv::default();
        let set = |e: &mut TexEnv, p: u32, v: u32| e.set(GL_TEXTURE_ENV, p, &[v as f32], UNITS);
        set(&mut e, GL_TEXTURE_ENV_MODE, GL_COMBINE).unwrap();
        set(&mut e, GL_COMBINE_RGB, GL_DOT3_RGBA).unwrap();
        set(&mut e, GL_COMBINE_ALPHA, GL_SUBTRACT).unwrap();
        set(&mut e, GL_SRC2_RGB, GL_TEXTURE7).unwrap();
        set(&mut e, GL_SOURCE1_ALPHA, GL_PRIMARY_COLOR).unwrap();
        set(&mut e, GL_OPERAND0_RGB, GL_ONE_MINUS_SRC_ALPHA).unwrap();
        set(&mut e, GL_OPERAND2_ALPHA, GL_ONE_MINUS_SRC_ALPHA).unwrap();
        e.set(GL_TEXTURE_ENV, GL_RGB_SCALE, &[4.0], UNITS).unwrap();
        e.set(GL_TEXTURE_ENV, GL_ALPHA_SCALE, &[2.0], UNITS)
            .unwrap();
        e.set(
            GL_TEXTURE_FILTER_CONTROL,
            GL_TEXTURE_LOD_BIAS,
            &[-2.5],
            UNITS,
        )
        .unwrap();
        // Clamped when specified (Mesa reads (0, 0.25, 1, 1) back).
        e.set(
            GL_TEXTURE_ENV,
            GL_TEXTURE_ENV_COLOR,
            &[-0.5, 0.25, 1.5, 2.0],
            UNITS,
        )
        .unwrap();
        let env = |p| get1(&e, GL_TEXTURE_ENV, p).1 as u32;
        assert_eq!(env(GL_TEXTURE_ENV_MODE), GL_COMBINE);
        assert_eq!(env(GL_COMBINE_RGB), GL_DOT3_RGBA);
        assert_eq!(env(GL_COMBINE_ALPHA), GL_SUBTRACT);
        assert_eq!(env(GL_SOURCE2_RGB), GL_TEXTURE7);
        assert_eq!(env(GL_SRC1_ALPHA), GL_PRIMARY_COLOR);
        assert_eq!(env(GL_OPERAND0_RGB), GL_ONE_MINUS_SRC_ALPHA);
        assert_eq!(env(GL_OPERAND2_ALPHA), GL_ONE_MINUS_SRC_ALPHA);
        assert_eq!(env(GL_RGB_SCALE), 4);
        assert_eq!(env(GL_ALPHA_SCALE), 2);
        assert_eq!(e.lod_bias, -2.5);
        assert_eq!(e.color, [0.0, 0.25, 1.0, 1.0]);
        // Enums through the float form are truncated (Mesa: 8448.7 → MODULATE).
        e.set(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, &[8448.7], UNITS)
            .unwrap();
        assert_eq!(e.mode, EnvMode::Modulate);
    }

    /// The glTexEnv / glGetTexEnv reference pages' errors; each case also
    /// measured on Mesa (texenv_probe's "note" lines) unless marked.
    #[test]
    fn errors_follow_the_reference_pages() {
        let mut e = TexEnv::default();
        let before = e;
        let enum_ = |e: &mut TexEnv, p: u32, v: u32| e.set(GL_TEXTURE_ENV, p, &[v as f32], UNITS);
        let inv_enum = Err(Error::InvalidEnum);
        assert_eq!(enum_(&mut e, GL_TEXTURE_ENV_MODE, GL_SUBTRACT), inv_enum);
        assert_eq!(enum_(&mut e, GL_COMBINE_ALPHA, GL_DOT3_RGB), inv_enum);
        assert_eq!(enum_(&mut e, GL_COMBINE_ALPHA, GL_DOT3_RGBA), inv_enum);
        assert_eq!(enum_(&mut e, GL_COMBINE_RGB, GL_DECAL), inv_enum);
        assert_eq!(enum_(&mut e, GL_SOURCE0_RGB, GL_TEXTURE8), inv_enum);
        // GL_ZERO / GL_ONE sources are ATI_texture_env_combine3, which
        // softgl does not expose (Mesa accepts them).
        assert_eq!(enum_(&mut e, GL_SOURCE0_RGB, GL_ZERO), inv_enum);
        assert_eq!(enum_(&mut e, GL_SOURCE0_ALPHA, GL_ONE), inv_enum);
        assert_eq!(enum_(&mut e, GL_OPERAND0_ALPHA, GL_SRC_COLOR), inv_enum);
        assert_eq!(
            enum_(&mut e, GL_OPERAND1_ALPHA, GL_ONE_MINUS_SRC_COLOR),
            inv_enum
        );
        assert_eq!(enum_(&mut e, GL_TEXTURE_LOD_BIAS, 0), inv_enum);
        let set = |e: &mut TexEnv, t: u32, p: u32, v: f32| e.set(t, p, &[v], UNITS);
        assert_eq!(
            set(
                &mut e,
                GL_TEXTURE_FILTER_CONTROL,
                GL_TEXTURE_ENV_MODE,
                8448.0
            ),
            inv_enum
        );
        assert_eq!(
            set(&mut e, GL_TEXTURE_2D, GL_TEXTURE_ENV_MODE, 8448.0),
            inv_enum
        );
        // Not on Mesa, which accepts glTexEnvf(GL_TEXTURE_ENV_COLOR): the
        // reference page lists no colour for the single-valued forms.
        assert_eq!(
            set(&mut e, GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, 0.5),
            inv_enum
        );
        assert_eq!(
            set(&mut e, GL_TEXTURE_ENV, GL_RGB_SCALE, 3.0),
            Err(Error::InvalidValue)
        );
        assert_eq!(
            set(&mut e, GL_TEXTURE_ENV, GL_ALPHA_SCALE, 0.0),
            Err(Error::InvalidValue)
        );
        assert_eq!(e, before);
        assert_eq!(
            e.get(GL_TEXTURE_ENV, GL_TEXTURE_LOD_BIAS),
            Err(Error::InvalidEnum)
        );
        assert_eq!(
            e.get(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_ENV_MODE),
            Err(Error::InvalidEnum)
        );
        assert_eq!(
            e.get(GL_TEXTURE_2D, GL_TEXTURE_ENV_MODE),
            Err(Error::InvalidEnum)
        );
        // GL_TEXTUREn needs n < units.
        assert_eq!(
            e.set(GL_TEXTURE_ENV, GL_SOURCE0_RGB, &[GL_TEXTURE1 as f32], 1),
            inv_enum
        );
        assert_eq!(
            e.set(GL_TEXTURE_ENV, GL_SOURCE0_RGB, &[GL_TEXTURE0 as f32], 1),
            Ok(())
        );
    }

    /// Hand-computed cases of tables 3.22–3.24.
    #[test]
    fn texture_functions_by_hand() {
        let e = |mode| TexEnv {
            mode,
            color: [0.25, 0.5, 0.75, 1.0],
            ..TexEnv::default()
        };
        let cp = [0.5, 0.5, 0.5, 0.5];
        let t = [0.25, 0.5, 1.0, 0.5];
        let ap = |env: &TexEnv, b: BaseFormat| env.apply(b, cp, cp, b.texel(t), &[]);
        use BaseFormat::*;
        assert_eq!(ap(&e(EnvMode::Replace), Alpha), [0.5, 0.5, 0.5, 0.5]);
        assert_eq!(ap(&e(EnvMode::Replace), Luminance), [0.25, 0.25, 0.25, 0.5]);
        assert_eq!(ap(&e(EnvMode::Modulate), Rgba), [0.125, 0.25, 0.5, 0.25]);
        assert_eq!(ap(&e(EnvMode::Decal), Rgba), [0.375, 0.5, 0.75, 0.5]);
        assert_eq!(ap(&e(EnvMode::Decal), Rgb), [0.25, 0.5, 1.0, 0.5]);
        assert_eq!(ap(&e(EnvMode::Decal), Intensity), cp);
        // BLEND INTENSITY (I = 0.25): C = Cc·I + Cp·(1 − I), A = Ac·I + Ap·(1 − I).
        assert_eq!(
            ap(&e(EnvMode::Blend), Intensity),
            [0.4375, 0.5, 0.5625, 0.625]
        );
        assert_eq!(ap(&e(EnvMode::Add), Rgb), [0.75, 1.0, 1.0, 0.5]);
        assert_eq!(ap(&e(EnvMode::Add), Intensity), [0.75, 0.75, 0.75, 0.75]);
        // Depth reaches the function as LUMINANCE unless mapped.
        assert_eq!(ap(&e(EnvMode::Replace), Depth), [0.25, 0.5, 1.0, 0.5]);
        // DOT3_RGB of (1, 0.5, 0.5) with itself: 4·(0.5·0.5) = 1.
        let mut d = TexEnv {
            mode: EnvMode::Combine,
            combine_rgb: CombineFn::Dot3Rgb,
            src_rgb: [Source::PrimaryColor, Source::PrimaryColor, Source::Constant],
            ..TexEnv::default()
        };
        let f = [1.0, 0.5, 0.5, 0.5];
        assert_eq!(d.apply(Rgba, f, f, [1.0; 4], &[]), [1.0, 1.0, 1.0, 0.5]);
        d.combine_rgb = CombineFn::Dot3Rgba;
        assert_eq!(d.apply(Rgba, f, f, [1.0; 4], &[]), [1.0; 4]);
        // Crossbar: unit 1's texel; an absent unit reads zero.
        d.combine_rgb = CombineFn::Add;
        d.src_rgb = [
            Source::TextureUnit(1),
            Source::TextureUnit(3),
            Source::Constant,
        ];
        let xb = [None, Some(([0.25, 0.5, 0.75, 1.0], Rgba))];
        assert_eq!(d.apply(Rgba, f, f, [1.0; 4], &xb), [0.25, 0.5, 0.75, 0.5]);
    }

    /// Measured on Mesa 22.3.6 llvmpipe (OSMesa): `texenv_probe 24` (24
    /// vectors of each of the 71 set-ups: every classic mode on every base
    /// format, 29 combiner set-ups with all functions, operands and scales,
    /// two-unit chains and crossbar references, also to disabled units).
    #[test]
    fn matches_mesa_measurements() {
        let setups = parse(include_str!("testdata/texenv_mesa.txt"));
        assert_eq!(setups.len(), 71);
        assert!(setups.iter().all(|s| s.vectors.len() == 24));
        let bad = mismatches(&setups);
        assert!(bad.is_empty(), "{}", bad.join("\n"));
    }

    /// The full probe output (4 096 vectors per set-up, ~290 000 lines):
    /// `gcc -O1 harness/c-tests/probes/texenv_probe.c -lOSMesa -lm -o p &&
    /// ./p > /tmp/texenv_full.txt`, then
    /// `SOFTGL_TEXENV_PROBE=/tmp/texenv_full.txt cargo test -p softgl --lib -- --ignored texenv`.
    #[test]
    #[ignore]
    fn matches_full_mesa_probe_output() {
        let path = std::env::var("SOFTGL_TEXENV_PROBE").expect("SOFTGL_TEXENV_PROBE=<file>");
        let setups = parse(&std::fs::read_to_string(path).unwrap());
        let bad = mismatches(&setups);
        assert!(bad.is_empty(), "{}", bad.join("\n"));
    }
}
