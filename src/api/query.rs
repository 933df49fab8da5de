//! Occlusion queries (GL 1.5 §4.1.7, §6.1.12): glGenQueries,
//! glDeleteQueries, glIsQuery, glBeginQuery/glEndQuery, glGetQueryiv,
//! glGetQueryObject{i,ui}v. glBeginQuery and glEndQuery are compiled
//! into display lists; the others execute at once (§5.4).

use crate::context::Context;
use crate::dlist::compile;
use crate::error::{Error, GlResult};
use crate::gl::*;

/// A query target: GL 1.5 has GL_SAMPLES_PASSED only.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum QueryTarget {
    SamplesPassed,
}

impl TryFrom<u32> for QueryTarget {
    type Error = Error;
    fn try_from(v: u32) -> Result<Self, Error> {
        match v {
            GL_SAMPLES_PASSED => Ok(QueryTarget::SamplesPassed),
            _ => Err(Error::InvalidEnum),
        }
    }
}

/// glGetQueryiv's `pname`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum QueryParam {
    CurrentQuery,
    CounterBits,
}

impl TryFrom<u32> for QueryParam {
    type Error = Error;
    fn try_from(v: u32) -> Result<Self, Error> {
        match v {
            GL_CURRENT_QUERY => Ok(QueryParam::CurrentQuery),
            GL_QUERY_COUNTER_BITS => Ok(QueryParam::CounterBits),
            _ => Err(Error::InvalidEnum),
        }
    }
}

/// glGetQueryObject's `pname`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum QueryObjectParam {
    Result,
    ResultAvailable,
}

impl TryFrom<u32> for QueryObjectParam {
    type Error = Error;
    fn try_from(v: u32) -> Result<Self, Error> {
        match v {
            GL_QUERY_RESULT => Ok(QueryObjectParam::Result),
            GL_QUERY_RESULT_AVAILABLE => Ok(QueryObjectParam::ResultAvailable),
            _ => Err(Error::InvalidEnum),
        }
    }
}

impl Context {
    /// glGenQueries: `n` unused names (not yet query objects). The GL 1.5
    /// text also forbids this while a query is active; the reference page
    /// and Mesa do not, and neither does softgl.
    pub fn gen_queries(&mut self, n: usize) -> GlResult<Vec<u32>> {
        self.outside_begin_end()?;
        self.queries.gen(n).ok_or(Error::OutOfMemory)
    }

    /// glDeleteQueries: unused names and 0 are ignored; deleting the
    /// active query ends it, its count dropped (as Mesa does).
    pub fn delete_queries(&mut self, ids: &[u32]) -> GlResult {
        self.outside_begin_end()?;
        for &id in ids {
            self.queries.delete(id);
        }
        Ok(())
    }

    /// glIsQuery: whether `id` names a query object (a name glBeginQuery
    /// has used); GL_INVALID_OPERATION inside glBegin/glEnd.
    pub fn is_query(&self, id: u32) -> GlResult<bool> {
        self.outside_begin_end()?;
        Ok(self.queries.is_query(id))
    }

    /// glBeginQuery: starts counting the samples that pass (§4.1.7).
    /// GL_INVALID_OPERATION for id 0 or while a query is active (which
    /// covers `id` being the active query).
    pub fn begin_query(&mut self, target: QueryTarget, id: u32) -> GlResult {
        compile!(self, |c| c.begin_query(target, id));
        let QueryTarget::SamplesPassed = target;
        self.outside_begin_end()?;
        if id == 0 || self.queries.active.is_some() {
            return Err(Error::InvalidOperation);
        }
        self.queries.begin(id);
        Ok(())
    }

    /// glEndQuery: GL_INVALID_OPERATION without an active query. Draws
    /// issued before it still add to its count as they are rasterized.
    pub fn end_query(&mut self, target: QueryTarget) -> GlResult {
        compile!(self, |c| c.end_query(target));
        let QueryTarget::SamplesPassed = target;
        self.outside_begin_end()?;
        if self.queries.active.take().is_none() {
            return Err(Error::InvalidOperation);
        }
        Ok(())
    }

    /// glGetQueryiv: the active query's name (0: none), or the counter's bits.
    pub fn get_query(&self, target: QueryTarget, pname: QueryParam) -> GlResult<i32> {
        let QueryTarget::SamplesPassed = target;
        self.outside_begin_end()?;
        Ok(match pname {
            QueryParam::CurrentQuery => self.queries.active.as_ref().map_or(0, |a| a.0 as i32),
            QueryParam::CounterBits => crate::query::COUNTER_BITS,
        })
    }

    /// glGetQueryObject: the result (the draws of the query are finished
    /// first), or its availability — always true, since asking finishes
    /// the queued drawing (§6.1.12 lets it take that long).
    /// GL_INVALID_OPERATION if `id` is no query object or is active.
    pub fn get_query_object(&mut self, id: u32, pname: QueryObjectParam) -> GlResult<u64> {
        let pname = match pname {
            QueryObjectParam::Result => GL_QUERY_RESULT,
            QueryObjectParam::ResultAvailable => GL_QUERY_RESULT_AVAILABLE,
        };
        self.get_query_object_enum(id, pname)
    }

    /// glGetQueryObject with an undecoded `pname`: an id that names no
    /// query object, or the active one, is GL_INVALID_OPERATION before a
    /// bad pname is GL_INVALID_ENUM (§6.1.12 gives no order; Mesa checks
    /// the id first).
    pub fn get_query_object_enum(&mut self, id: u32, pname: u32) -> GlResult<u64> {
        self.outside_begin_end()?;
        let Some(c) = self.queries.counter(id).cloned() else {
            return Err(Error::InvalidOperation);
        };
        if self.queries.active.as_ref().is_some_and(|a| a.0 == id) {
            return Err(Error::InvalidOperation);
        }
        let pname = QueryObjectParam::try_from(pname)?;
        self.flush_scene();
        Ok(match pname {
            QueryObjectParam::Result => c.get(),
            QueryObjectParam::ResultAvailable => 1,
        })
    }
}
