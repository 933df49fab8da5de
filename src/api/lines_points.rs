//! Point and line rasterization commands (GL 1.5 §3.3, §3.4): glLineWidth,
//! glLineStipple, glPointParameter*, and their queries (tables 6.11,
//! 6.12, 6.27). glPointSize is in `raster_state`.

use crate::context::Context;
use crate::dlist::compile;
use crate::error::{Error, GlResult};
use crate::gl::*;
use crate::raster::points::MAX_POINT_SIZE;

use super::GetKind;

/// The largest line width, aliased and smooth, as llvmpipe reports it.
pub const MAX_LINE_WIDTH: f32 = 255.0;

/// glPointParameter parameters (GL 1.5 §3.3).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum PointParam {
    SizeMin,
    SizeMax,
    FadeThresholdSize,
    /// Three coefficients; only glPointParameterfv/iv take it.
    DistanceAttenuation,
}

impl TryFrom<u32> for PointParam {
    type Error = Error;
    fn try_from(v: u32) -> Result<Self, Error> {
        Ok(match v {
            GL_POINT_SIZE_MIN => PointParam::SizeMin,
            GL_POINT_SIZE_MAX => PointParam::SizeMax,
            GL_POINT_FADE_THRESHOLD_SIZE => PointParam::FadeThresholdSize,
            GL_POINT_DISTANCE_ATTENUATION => PointParam::DistanceAttenuation,
            _ => return Err(Error::InvalidEnum),
        })
    }
}

impl PointParam {
    /// Number of values the parameter takes.
    pub fn count(self) -> usize {
        match self {
            PointParam::DistanceAttenuation => 3,
            _ => 1,
        }
    }
}

impl Context {
    /// glLineWidth (GL 1.5 §3.4.2): GL_INVALID_VALUE unless width > 0.
    /// Aliased lines use the width rounded to an integer (half up, as
    /// llvmpipe does); the value is kept as given.
    pub fn line_width(&mut self, width: f32) -> GlResult {
        compile!(self, |c| c.line_width(width));
        self.outside_begin_end()?;
        if width.is_nan() || width <= 0.0 {
            return Err(Error::InvalidValue);
        }
        self.st.raster.line_width = width;
        Ok(())
    }

    /// glLineStipple (GL 1.5 §3.4.3): `factor` is clamped to 1..=256.
    pub fn line_stipple(&mut self, factor: i32, pattern: u16) -> GlResult {
        compile!(self, |c| c.line_stipple(factor, pattern));
        self.outside_begin_end()?;
        self.st.raster.stipple_factor = factor.clamp(1, 256) as u16;
        self.st.raster.stipple_pattern = pattern;
        Ok(())
    }

    /// glPointParameterf / glPointParameteri: the single-valued parameters
    /// (GL_POINT_DISTANCE_ATTENUATION needs the vector form: GL_INVALID_ENUM).
    pub fn point_parameter(&mut self, pname: PointParam, value: f32) -> GlResult {
        compile!(self, |c| c.point_parameter(pname, value));
        self.outside_begin_end()?;
        if pname.count() != 1 {
            return Err(Error::InvalidEnum);
        }
        self.point_parameter_v(pname, &[value])
    }

    /// glPointParameterfv / glPointParameteriv (GL 1.5 §3.3): sizes and the
    /// fade threshold must be ≥ 0 (GL_INVALID_VALUE); `values` holds
    /// `pname.count()` values (fewer: GL_INVALID_VALUE).
    pub fn point_parameter_v(&mut self, pname: PointParam, values: &[f32]) -> GlResult {
        compile!(self, [values = values.to_vec()], |c| c
            .point_parameter_v(pname, &values));
        self.outside_begin_end()?;
        if values.len() < pname.count() {
            return Err(Error::InvalidValue);
        }
        let v = values[0];
        let p = &mut self.st.raster.point;
        match pname {
            PointParam::DistanceAttenuation => {
                p.attenuation = [values[0], values[1], values[2]];
                return Ok(());
            }
            _ if v.is_nan() || v < 0.0 => return Err(Error::InvalidValue),
            PointParam::SizeMin => p.size_min = v,
            PointParam::SizeMax => p.size_max = v,
            PointParam::FadeThresholdSize => p.fade_threshold = v,
        }
        Ok(())
    }

    /// The glGet values of points and lines (tables 6.11, 6.12, 6.27), or
    /// None if `pname` is not one of them.
    pub(crate) fn get_lines_points(&self, pname: u32) -> Option<(GetKind, Vec<f64>)> {
        use GetKind::{Float, Int};
        let r = &self.st.raster;
        let range = |max: f32| vec![1.0, max as f64];
        Some(match pname {
            GL_POINT_SIZE => (Float, vec![r.point_size as f64]),
            GL_POINT_SIZE_MIN => (Float, vec![r.point.size_min as f64]),
            GL_POINT_SIZE_MAX => (Float, vec![r.point.size_max as f64]),
            GL_POINT_FADE_THRESHOLD_SIZE => (Float, vec![r.point.fade_threshold as f64]),
            GL_POINT_DISTANCE_ATTENUATION => (
                Float,
                r.point.attenuation.iter().map(|&c| c as f64).collect(),
            ),
            GL_LINE_WIDTH => (Float, vec![r.line_width as f64]),
            GL_LINE_STIPPLE_PATTERN => (Int, vec![r.stipple_pattern as f64]),
            GL_LINE_STIPPLE_REPEAT => (Int, vec![r.stipple_factor as f64]),
            // GL_SMOOTH_POINT_SIZE_RANGE and GL_SMOOTH_LINE_WIDTH_RANGE are
            // the same enums; the ranges and granularities are llvmpipe's.
            GL_POINT_SIZE_RANGE | GL_ALIASED_POINT_SIZE_RANGE => (Float, range(MAX_POINT_SIZE)),
            GL_LINE_WIDTH_RANGE | GL_ALIASED_LINE_WIDTH_RANGE => (Float, range(MAX_LINE_WIDTH)),
            GL_POINT_SIZE_GRANULARITY | GL_LINE_WIDTH_GRANULARITY => (Float, vec![0.1f32 as f64]),
            _ => return None,
        })
    }
}
