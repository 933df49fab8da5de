//! Pixel transfer operations (GL 1.5 §3.6.5, table 6.17/6.18):
//! glPixelTransfer state (scale, bias, MAP_COLOR, MAP_STENCIL, index
//! shift and offset), the pixel maps of glPixelMap, and their application
//! to colour, depth and index groups. Colour groups are scaled and biased,
//! then mapped through the R_TO_R… tables when MAP_COLOR is on; the
//! caller clamps afterwards (§3.6.4 "Final Conversion").

use crate::error::{Error, GlResult};
use crate::gl::*;

/// GL_MAX_PIXEL_MAP_TABLE (as llvmpipe).
pub const MAX_MAP: usize = 256;

/// The ten pixel maps (table 3.3), in GL_PIXEL_MAP_I_TO_I order.
pub const MAPS: [u32; 10] = [
    GL_PIXEL_MAP_I_TO_I,
    GL_PIXEL_MAP_S_TO_S,
    GL_PIXEL_MAP_I_TO_R,
    GL_PIXEL_MAP_I_TO_G,
    GL_PIXEL_MAP_I_TO_B,
    GL_PIXEL_MAP_I_TO_A,
    GL_PIXEL_MAP_R_TO_R,
    GL_PIXEL_MAP_G_TO_G,
    GL_PIXEL_MAP_B_TO_B,
    GL_PIXEL_MAP_A_TO_A,
];

/// Index of a map enum in [`MAPS`].
pub fn map_index(map: u32) -> GlResult<usize> {
    MAPS.iter()
        .position(|&m| m == map)
        .ok_or(Error::InvalidEnum)
}

/// Whether a map's domain is indices (its size must be a power of two).
pub fn is_index_map(i: usize) -> bool {
    i < 6
}

/// Whether a map's values are colours (in [0,1]; integer forms normalize).
pub fn is_color_map(i: usize) -> bool {
    i >= 2
}

/// The pixel transfer state.
#[derive(Clone, Debug, PartialEq)]
pub struct PixelTransfer {
    pub map_color: bool,
    pub map_stencil: bool,
    pub index_shift: i32,
    pub index_offset: i32,
    /// R, G, B, A scale and bias.
    pub scale: [f32; 4],
    pub bias: [f32; 4],
    pub depth_scale: f32,
    pub depth_bias: f32,
    /// The maps, each with at least one entry (initially one zero, §3.6.3).
    pub maps: [Vec<f32>; 10],
}

impl Default for PixelTransfer {
    fn default() -> Self {
        PixelTransfer {
            map_color: false,
            map_stencil: false,
            index_shift: 0,
            index_offset: 0,
            scale: [1.0; 4],
            bias: [0.0; 4],
            depth_scale: 1.0,
            depth_bias: 0.0,
            maps: std::array::from_fn(|_| vec![0.0]),
        }
    }
}

impl PixelTransfer {
    /// glPixelTransfer{if}: GL_INVALID_ENUM for an unknown pname (the
    /// imaging subset's are not part of softgl).
    pub fn set(&mut self, pname: u32, v: f32) -> GlResult {
        match pname {
            GL_MAP_COLOR => self.map_color = v != 0.0,
            GL_MAP_STENCIL => self.map_stencil = v != 0.0,
            // Integer state: a float rounds.
            GL_INDEX_SHIFT => self.index_shift = v.round() as i32,
            GL_INDEX_OFFSET => self.index_offset = v.round() as i32,
            GL_RED_SCALE => self.scale[0] = v,
            GL_GREEN_SCALE => self.scale[1] = v,
            GL_BLUE_SCALE => self.scale[2] = v,
            GL_ALPHA_SCALE => self.scale[3] = v,
            GL_RED_BIAS => self.bias[0] = v,
            GL_GREEN_BIAS => self.bias[1] = v,
            GL_BLUE_BIAS => self.bias[2] = v,
            GL_ALPHA_BIAS => self.bias[3] = v,
            GL_DEPTH_SCALE => self.depth_scale = v,
            GL_DEPTH_BIAS => self.depth_bias = v,
            _ => return Err(Error::InvalidEnum),
        }
        Ok(())
    }

    /// The value of a glPixelTransfer pname for glGet, if it is one.
    pub fn get(&self, pname: u32) -> Option<f64> {
        let b = |x: bool| if x { 1.0 } else { 0.0 };
        Some(match pname {
            GL_MAP_COLOR => b(self.map_color),
            GL_MAP_STENCIL => b(self.map_stencil),
            GL_INDEX_SHIFT => self.index_shift as f64,
            GL_INDEX_OFFSET => self.index_offset as f64,
            GL_RED_SCALE => self.scale[0] as f64,
            GL_GREEN_SCALE => self.scale[1] as f64,
            GL_BLUE_SCALE => self.scale[2] as f64,
            GL_ALPHA_SCALE => self.scale[3] as f64,
            GL_RED_BIAS => self.bias[0] as f64,
            GL_GREEN_BIAS => self.bias[1] as f64,
            GL_BLUE_BIAS => self.bias[2] as f64,
            GL_ALPHA_BIAS => self.bias[3] as f64,
            GL_DEPTH_SCALE => self.depth_scale as f64,
            GL_DEPTH_BIAS => self.depth_bias as f64,
            _ => return None,
        })
    }

    /// glPixelMap: replaces map `map` with `values` (GL_INVALID_VALUE for
    /// a size outside 1..=GL_MAX_PIXEL_MAP_TABLE, or an index map whose
    /// size is not a power of two, §3.6.3).
    pub fn set_map(&mut self, map: u32, values: &[f32]) -> GlResult {
        let i = map_index(map)?;
        let n = values.len();
        if n == 0 || n > MAX_MAP || (is_index_map(i) && !n.is_power_of_two()) {
            return Err(Error::InvalidValue);
        }
        self.maps[i] = values.to_vec();
        Ok(())
    }

    /// True when colour groups pass unchanged.
    pub fn color_identity(&self) -> bool {
        !self.map_color && self.scale == [1.0; 4] && self.bias == [0.0; 4]
    }

    /// True when depth values pass unchanged.
    pub fn depth_identity(&self) -> bool {
        self.depth_scale == 1.0 && self.depth_bias == 0.0
    }

    /// Scale, bias and (with MAP_COLOR) the colour maps of one RGBA group;
    /// a map looks up clamp(c)·(size − 1) rounded (§3.6.5).
    pub fn color(&self, c: [f32; 4]) -> [f32; 4] {
        let mut o: [f32; 4] = std::array::from_fn(|k| c[k] * self.scale[k] + self.bias[k]);
        if self.map_color {
            for (k, v) in o.iter_mut().enumerate() {
                let m = &self.maps[6 + k];
                let i = (v.clamp(0.0, 1.0) * (m.len() - 1) as f32).round() as usize;
                *v = m[i.min(m.len() - 1)];
            }
        }
        o
    }

    /// Depth scale and bias (§3.6.5).
    pub fn depth(&self, z: f32) -> f32 {
        z * self.depth_scale + self.depth_bias
    }

    /// Index shift and offset (§3.6.5 "Arithmetic on Indices").
    pub fn shift_offset(&self, s: u32) -> i64 {
        let sh = self.index_shift;
        if sh >= 0 {
            (s as i64) << sh.min(31)
        } else {
            (s as i64) >> (-sh).min(31)
        }
        .wrapping_add(self.index_offset as i64)
    }

    /// Index shift and offset, then MAP_STENCIL for stencil indices
    /// (§3.6.5, "Arithmetic on Indices", "Stencil Index Lookup").
    pub fn stencil(&self, s: u32) -> u32 {
        let v = self.shift_offset(s);
        if self.map_stencil {
            let m = &self.maps[1];
            let i = (v as usize) & (m.len() - 1);
            m[i].max(0.0) as u32
        } else {
            v as u32
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn scale_bias_and_maps() {
        let mut t = PixelTransfer::default();
        assert!(t.color_identity());
        t.set(GL_RED_SCALE, 0.5).unwrap();
        t.set(GL_BLUE_BIAS, 0.25).unwrap();
        assert_eq!(t.color([1.0, 0.5, 0.5, 1.0]), [0.5, 0.5, 0.75, 1.0]);
        assert_eq!(t.set(GL_TEXTURE_2D, 1.0), Err(Error::InvalidEnum));
        // The default maps have one entry, 0: MAP_COLOR maps all to 0.
        t.set(GL_MAP_COLOR, 1.0).unwrap();
        assert_eq!(t.color([1.0; 4]), [0.0; 4]);
        t.set_map(GL_PIXEL_MAP_R_TO_R, &[0.0, 0.25, 1.0]).unwrap();
        t.set(GL_RED_SCALE, 1.0).unwrap();
        assert_eq!(t.color([1.0, 0.0, 0.0, 0.0])[0], 1.0);
        assert_eq!(t.color([0.5, 0.0, 0.0, 0.0])[0], 0.25);
        assert_eq!(
            t.set_map(GL_PIXEL_MAP_I_TO_R, &[0.0, 0.5, 1.0]),
            Err(Error::InvalidValue),
            "index maps need a power-of-two size"
        );
        assert_eq!(
            t.set_map(GL_PIXEL_MAP_R_TO_R, &[]),
            Err(Error::InvalidValue)
        );
        assert_eq!(t.set_map(GL_RED_SCALE, &[1.0]), Err(Error::InvalidEnum));
    }

    #[test]
    fn stencil_shift_offset_map() {
        let mut t = PixelTransfer::default();
        t.set(GL_INDEX_SHIFT, 2.0).unwrap();
        t.set(GL_INDEX_OFFSET, 1.0).unwrap();
        assert_eq!(t.stencil(3), 13);
        t.set(GL_INDEX_SHIFT, -1.0).unwrap();
        assert_eq!(t.stencil(6), 4);
    }
}
