//! Lighting commands (GL 1.5 §2.14): glLight, glLightModel, glMaterial,
//! glColorMaterial, glGetLight, glGetMaterial.

use crate::context::Context;
use crate::dlist::compile;
use crate::enums::*;
use crate::error::{Error, GlResult};
use crate::light::{Material, MaterialRun};

fn take<const N: usize>(params: &[f32]) -> GlResult<[f32; N]> {
    params
        .get(..N)
        .and_then(|s| s.try_into().ok())
        .ok_or(Error::InvalidValue)
}

impl Context {
    /// glLight{f,i}[v]: `params` holds `pname.count()` values (integer
    /// colours already mapped to [-1, 1]). GL_POSITION is transformed by
    /// the current modelview matrix, GL_SPOT_DIRECTION by its upper 3×3
    /// (§2.14.1). GL_INVALID_VALUE for a spot exponent outside [0,128], a
    /// cutoff outside [0,90] other than 180, a negative attenuation.
    pub fn light(&mut self, light: Light, pname: LightParam, params: &[f32]) -> GlResult {
        compile!(self, [params = params.to_vec()], |c| c
            .light(light, pname, &params));
        self.outside_begin_end()?;
        let i = light.0 as usize;
        if i >= crate::light::MAX_LIGHTS {
            return Err(Error::InvalidEnum);
        }
        let mv = *self.st.transform.modelview.top();
        let s = &mut self.st.light.lights[i];
        match pname {
            LightParam::Ambient => s.ambient = take(params)?,
            LightParam::Diffuse => s.diffuse = take(params)?,
            LightParam::Specular => s.specular = take(params)?,
            LightParam::Position => s.position = mv.transform(take(params)?),
            LightParam::SpotDirection => {
                let d: [f32; 3] = take(params)?;
                let t = mv.transform([d[0], d[1], d[2], 0.0]);
                s.spot_direction = [t[0], t[1], t[2]];
            }
            LightParam::SpotExponent => {
                let [e] = take(params)?;
                if !(0.0..=128.0).contains(&e) {
                    return Err(Error::InvalidValue);
                }
                s.spot_exponent = e;
            }
            LightParam::SpotCutoff => {
                let [c] = take(params)?;
                if !((0.0..=90.0).contains(&c) || c == 180.0) {
                    return Err(Error::InvalidValue);
                }
                s.spot_cutoff = c;
            }
            LightParam::ConstantAttenuation
            | LightParam::LinearAttenuation
            | LightParam::QuadraticAttenuation => {
                let [k] = take(params)?;
                if k.is_nan() || k < 0.0 {
                    return Err(Error::InvalidValue);
                }
                let j = match pname {
                    LightParam::ConstantAttenuation => 0,
                    LightParam::LinearAttenuation => 1,
                    _ => 2,
                };
                s.attenuation[j] = k;
            }
        }
        Ok(())
    }

    /// glGetLight{f,i}v as floats (eye-space position and direction).
    pub fn get_light(&self, light: Light, pname: LightParam) -> GlResult<Vec<f32>> {
        self.outside_begin_end()?;
        let s = self
            .st
            .light
            .lights
            .get(light.0 as usize)
            .ok_or(Error::InvalidEnum)?;
        Ok(match pname {
            LightParam::Ambient => s.ambient.to_vec(),
            LightParam::Diffuse => s.diffuse.to_vec(),
            LightParam::Specular => s.specular.to_vec(),
            LightParam::Position => s.position.to_vec(),
            LightParam::SpotDirection => s.spot_direction.to_vec(),
            LightParam::SpotExponent => vec![s.spot_exponent],
            LightParam::SpotCutoff => vec![s.spot_cutoff],
            LightParam::ConstantAttenuation => vec![s.attenuation[0]],
            LightParam::LinearAttenuation => vec![s.attenuation[1]],
            LightParam::QuadraticAttenuation => vec![s.attenuation[2]],
        })
    }

    /// glLightModel{f,i}[v]. GL_LIGHT_MODEL_COLOR_CONTROL takes
    /// GL_SINGLE_COLOR or GL_SEPARATE_SPECULAR_COLOR (as a float), anything
    /// else is GL_INVALID_ENUM.
    pub fn light_model(&mut self, pname: LightModelParam, params: &[f32]) -> GlResult {
        compile!(self, [params = params.to_vec()], |c| c
            .light_model(pname, &params));
        self.outside_begin_end()?;
        let l = &mut self.st.light;
        match pname {
            LightModelParam::Ambient => l.model_ambient = take(params)?,
            LightModelParam::LocalViewer => l.local_viewer = take::<1>(params)?[0] != 0.0,
            LightModelParam::TwoSide => l.two_side = take::<1>(params)?[0] != 0.0,
            LightModelParam::ColorControl => {
                let [v] = take(params)?;
                l.separate_specular = match v as u32 {
                    _ if v != v.trunc() => return Err(Error::InvalidEnum),
                    crate::gl::GL_SINGLE_COLOR => false,
                    crate::gl::GL_SEPARATE_SPECULAR_COLOR => true,
                    _ => return Err(Error::InvalidEnum),
                };
            }
        }
        Ok(())
    }

    /// glMaterial{f,i}[v]; allowed between glBegin and glEnd, where it
    /// changes the material from the next vertex on. GL_INVALID_VALUE for
    /// a shininess outside [0,128]. While GL_COLOR_MATERIAL is on, the
    /// parameters it tracks ignore glMaterial, as in Mesa (the current
    /// colour takes precedence, §2.14.3).
    pub fn material(&mut self, face: Face, pname: MaterialParam, params: &[f32]) -> GlResult {
        compile!(self, [params = params.to_vec()], |c| c
            .material(face, pname, &params));
        let mut v = [0.0f32; 4];
        let n = pname.count();
        v[..n].copy_from_slice(params.get(..n).ok_or(Error::InvalidValue)?);
        if pname == MaterialParam::Shininess && !(0.0..=128.0).contains(&v[0]) {
            return Err(Error::InvalidValue);
        }
        let l = &self.st.light;
        let tracked = |p: MaterialParam| {
            use ColorMaterialMode as M;
            l.color_material
                && match (l.color_material_mode, p) {
                    (M::Ambient, MaterialParam::Ambient)
                    | (M::Diffuse, MaterialParam::Diffuse)
                    | (M::Specular, MaterialParam::Specular)
                    | (M::Emission, MaterialParam::Emission) => true,
                    (M::AmbientAndDiffuse, p) => {
                        matches!(p, MaterialParam::Ambient | MaterialParam::Diffuse)
                    }
                    _ => false,
                }
        };
        let track_faces = if l.color_material {
            l.tracked_faces()
        } else {
            &[]
        };
        let faces: &[usize] = match face {
            Face::Front => &[0],
            Face::Back => &[1],
            Face::FrontAndBack => &[0, 1],
        };
        if self.begin.is_some() && self.mat_runs.is_empty() {
            self.mat_runs.push(MaterialRun {
                start: 0,
                material: self.st.light.material,
            });
        }
        let params_of = |p: MaterialParam| -> &'static [MaterialParam] {
            match p {
                MaterialParam::AmbientAndDiffuse => {
                    &[MaterialParam::Ambient, MaterialParam::Diffuse]
                }
                MaterialParam::Ambient => &[MaterialParam::Ambient],
                MaterialParam::Diffuse => &[MaterialParam::Diffuse],
                MaterialParam::Specular => &[MaterialParam::Specular],
                MaterialParam::Emission => &[MaterialParam::Emission],
                MaterialParam::Shininess => &[MaterialParam::Shininess],
                MaterialParam::ColorIndexes => &[MaterialParam::ColorIndexes],
            }
        };
        let mut new = self.st.light.material;
        for &f in faces {
            for &p in params_of(pname) {
                if track_faces.contains(&f) && tracked(p) {
                    continue;
                }
                set_material(&mut new[f], p, v);
            }
        }
        self.st.light.material = new;
        if self.begin.is_some() {
            let start = self.verts.len();
            match self.mat_runs.last_mut() {
                Some(r) if r.start == start => r.material = new,
                _ => self.mat_runs.push(MaterialRun {
                    start,
                    material: new,
                }),
            }
        }
        Ok(())
    }

    /// glGetMaterial{f,i}v: `face` is GL_FRONT or GL_BACK.
    pub fn get_material(&self, face: Face, pname: MaterialParam) -> GlResult<Vec<f32>> {
        self.outside_begin_end()?;
        let m = match face {
            Face::Front => &self.st.light.material[0],
            Face::Back => &self.st.light.material[1],
            Face::FrontAndBack => return Err(Error::InvalidEnum),
        };
        Ok(match pname {
            MaterialParam::Ambient => m.ambient.to_vec(),
            MaterialParam::Diffuse => m.diffuse.to_vec(),
            MaterialParam::Specular => m.specular.to_vec(),
            MaterialParam::Emission => m.emission.to_vec(),
            MaterialParam::Shininess => vec![m.shininess],
            MaterialParam::ColorIndexes => m.indexes.to_vec(),
            MaterialParam::AmbientAndDiffuse => return Err(Error::InvalidEnum),
        })
    }

    /// glColorMaterial. While GL_COLOR_MATERIAL is on, the newly tracked
    /// parameters take the current colour at once (as Mesa does).
    pub fn color_material(&mut self, face: Face, mode: ColorMaterialMode) -> GlResult {
        compile!(self, |c| c.color_material(face, mode));
        self.outside_begin_end()?;
        let l = &mut self.st.light;
        l.color_material_face = face;
        l.color_material_mode = mode;
        l.track_color(self.st.current.color);
        Ok(())
    }
}

fn set_material(m: &mut Material, p: MaterialParam, v: [f32; 4]) {
    match p {
        MaterialParam::Ambient => m.ambient = v,
        MaterialParam::Diffuse => m.diffuse = v,
        MaterialParam::Specular => m.specular = v,
        MaterialParam::Emission => m.emission = v,
        MaterialParam::Shininess => m.shininess = v[0],
        MaterialParam::ColorIndexes => m.indexes = [v[0], v[1], v[2]],
        MaterialParam::AmbientAndDiffuse => {
            m.ambient = v;
            m.diffuse = v;
        }
    }
}
