//! The rasterizer's worker threads and the scene in flight.
//!
//! A context keeps `threads − 1` workers for its whole life (a thread
//! spawn per flush cost gears ~4 % a frame). A full scene is *submitted*:
//! the workers start on its tiles and the caller goes back to binning the
//! next scene — llvmpipe's double-buffered scenes, so that set-up and
//! binning overlap rasterization. At most one scene is in flight: the next
//! submit, and every reader of the framebuffer (through
//! `Context::flush_scene`), first *waits* for it, running its unclaimed
//! tiles on the calling thread meanwhile. Each tile still runs its
//! commands in submission order, scene after scene, so the image does not
//! depend on the thread count.

use std::panic::{catch_unwind, resume_unwind, AssertUnwindSafe};
use std::sync::atomic::{AtomicU64, AtomicUsize, Ordering};
use std::sync::Arc;
use std::thread::JoinHandle;

use parking_lot::{Condvar, Mutex};

use super::copy_out::OutBuffer;
use super::Scene;
use crate::framebuffer::Framebuffer;

/// Binned tile commands worth an early submit ([`Pool::wants`]): a
/// full-window clear at 640×480 is 80.
pub const EARLY_CMDS: usize = 64;

/// One submitted scene and the tiles it touches.
struct Job {
    scene: Scene,
    fb: Arc<Framebuffer>,
    /// Indices of the tiles to run: those with commands, or all of them
    /// when they are copied out.
    work: Vec<usize>,
    /// The next unclaimed entry of `work`.
    next: AtomicUsize,
    /// Where each tile is written after its commands ([`Pool::finish_into`]).
    out: Option<OutBuffer>,
}

impl Job {
    fn new(scene: Scene, fb: Arc<Framebuffer>, out: Option<OutBuffer>) -> Self {
        let work = (0..scene.bins.len())
            .filter(|&i| out.is_some() || !scene.bins[i].is_empty())
            .collect();
        Job {
            scene,
            fb,
            work,
            next: AtomicUsize::new(0),
            out,
        }
    }

    /// Runs tiles until none is left unclaimed.
    fn help(&self) {
        let fma = crate::cpu::has_fma();
        loop {
            let k = self.next.fetch_add(1, Ordering::Relaxed);
            let Some(&t) = self.work.get(k) else { break };
            let mut tile = self.fb.tiles[t].lock();
            super::run_bin(&self.scene, &mut tile, &self.scene.bins[t], fma);
            if let Some(out) = &self.out {
                out.write_tile(&tile);
            }
        }
    }
}

/// What the workers and the submitting thread share.
#[derive(Default)]
struct State {
    /// The scene in flight (None once its submitter has stopped waiting).
    job: Option<Arc<Job>>,
    /// A worker's tile panicked (re-raised on the waiting thread).
    panicked: bool,
    shutdown: bool,
    /// Workers asleep on `wake` (a submit notifies only if there are any).
    sleepers: usize,
}

#[derive(Default)]
struct Shared {
    state: Mutex<State>,
    /// Bumped at each submit, so a worker takes each job once.
    posted: AtomicU64,
    /// Workers holding a job.
    ///
    /// Both change only under the `state` lock (so the condvars miss no
    /// change) and are atomics so that [`spin_until`] can read them
    /// without it.
    active: AtomicUsize,
    /// Workers wait here for a job (or shutdown).
    wake: Condvar,
    /// The waiting thread waits here for `active == 0`.
    idle: Condvar,
}

/// The worker threads of one context and its scene in flight.
pub struct Pool {
    threads: usize,
    shared: Arc<Shared>,
    workers: Vec<JoinHandle<()>>,
    in_flight: Option<Arc<Job>>,
    /// An emptied scene, to bin into after the next submit.
    spare: Option<Scene>,
}

impl Pool {
    /// A pool rasterizing with `threads` threads (the caller's included);
    /// the workers start at the first submit that needs them.
    pub fn new(threads: usize) -> Self {
        Pool {
            threads: threads.max(1),
            shared: Arc::default(),
            workers: Vec::new(),
            in_flight: None,
            spare: None,
        }
    }

    /// Starts rasterizing `scene` into `fb` and leaves an empty scene (of
    /// the same framebuffer and primitive limit) in its place. With one
    /// thread, or one tile to run, the scene runs now on this thread.
    pub fn submit(&mut self, scene: &mut Scene, fb: &Arc<Framebuffer>) {
        if scene.is_empty() {
            return;
        }
        self.wait();
        let job = Job::new(self.take(scene, fb), fb.clone(), None);
        self.start(job);
    }

    /// Rasterizes `scene` (after the one in flight) and writes every tile
    /// into `out` as soon as its commands have run; returns when all is
    /// written.
    pub(crate) fn finish_into(&mut self, scene: &mut Scene, fb: &Arc<Framebuffer>, out: OutBuffer) {
        self.wait();
        let job = Job::new(self.take(scene, fb), fb.clone(), Some(out));
        self.start(job);
        // `out` borrows the caller's buffer: no job may outlive this call.
        self.wait();
    }

    /// `scene`'s contents, leaving an empty scene in its place.
    fn take(&mut self, scene: &mut Scene, fb: &Framebuffer) -> Scene {
        let limit = scene.prim_limit;
        let next = match self.spare.take() {
            Some(s) if s.fits(fb) => s.with_prim_limit(Some(limit)),
            _ => Scene::new(fb).with_prim_limit(Some(limit)),
        };
        std::mem::replace(scene, next)
    }

    /// Hands `job` to the workers, or runs it now if that is all it needs
    /// (nothing may be in flight).
    fn start(&mut self, job: Job) {
        if self.threads == 1 || job.work.len() <= 1 || !self.start_workers() {
            job.help();
            self.recycle(job);
            return;
        }
        let job = Arc::new(job);
        let sleepers = {
            let mut st = self.shared.state.lock();
            st.job = Some(job.clone());
            let posted = self.shared.posted.load(Ordering::Relaxed);
            self.shared.posted.store(posted + 1, Ordering::Release);
            st.sleepers
        };
        // Workers still spinning from their last job see `posted`; only
        // sleeping ones need the (system-call) wake-up.
        if sleepers > 0 {
            self.shared.wake.notify_all();
        }
        self.in_flight = Some(job);
    }

    /// Submits `scene` when it is full ([`Scene::is_full`]) or [`Self::wants`]
    /// it; true if it did (`scene` is then a new, empty one).
    #[inline]
    pub fn submit_if_due(&mut self, scene: &mut Scene, fb: &Arc<Framebuffer>) -> bool {
        let due = scene.is_full() || self.wants(scene);
        if due {
            self.submit(scene, fb);
        }
        due
    }

    /// Rasterizing threads, the caller's included.
    pub fn threads(&self) -> usize {
        self.threads
    }

    /// Whether `scene` should be submitted before it is full: nothing is
    /// in flight (the first scene after a flush, say a frame's clear and
    /// first batch) and the scene holds enough to be worth a wake-up
    /// ([`EARLY_CMDS`]), so that rasterization starts while the caller is
    /// still transforming and binning. Later scenes wait until full:
    /// smaller ones cost more wake-ups than they overlap.
    #[inline]
    fn wants(&self, scene: &Scene) -> bool {
        self.threads > 1 && self.in_flight.is_none() && scene.cmd_count >= EARLY_CMDS
    }

    /// Returns when the scene in flight (if any) is fully rasterized,
    /// running its unclaimed tiles on this thread meanwhile.
    pub fn wait(&mut self) {
        let Some(job) = self.in_flight.take() else {
            return;
        };
        let mine = catch_unwind(AssertUnwindSafe(|| job.help()));
        // The workers' last tiles usually end within microseconds.
        spin_until(|| self.shared.active.load(Ordering::Acquire) == 0);
        let theirs = {
            let mut st = self.shared.state.lock();
            // Workers that wake from now on find nothing to do.
            st.job = None;
            while self.shared.active.load(Ordering::Acquire) > 0 {
                self.shared.idle.wait(&mut st);
            }
            std::mem::take(&mut st.panicked)
        };
        if let Err(p) = mine {
            resume_unwind(p);
        }
        if theirs {
            panic!("a rasterizer worker panicked");
        }
        // Every worker has dropped its handle before leaving `active`.
        if let Ok(job) = Arc::try_unwrap(job) {
            self.recycle(job);
        }
    }

    /// Keeps the job's scene, emptied, for the next submit.
    fn recycle(&mut self, mut job: Job) {
        job.scene.reset();
        self.spare = Some(job.scene);
    }

    /// Spawns the workers if they are not running; false if none could be.
    fn start_workers(&mut self) -> bool {
        while self.workers.len() < self.threads - 1 {
            let shared = self.shared.clone();
            let spawned = std::thread::Builder::new()
                .name("softgl-raster".into())
                .spawn(move || worker(&shared));
            match spawned {
                Ok(h) => self.workers.push(h),
                // Out of threads: rasterize with those there are.
                Err(_) => break,
            }
        }
        !self.workers.is_empty()
    }
}

impl Drop for Pool {
    fn drop(&mut self) {
        // A panic here (re-raised from a worker) must not abort the host
        // by unwinding out of a drop during unwinding.
        let _ = catch_unwind(AssertUnwindSafe(|| self.wait()));
        self.shared.state.lock().shutdown = true;
        self.shared.wake.notify_all();
        for h in self.workers.drain(..) {
            let _ = h.join();
        }
    }
}

/// A worker: waits for a job, runs tiles until none is left, repeats.
fn worker(shared: &Shared) {
    let mut seen = 0;
    loop {
        // Frames submit their next scene soon after the last: a short spin
        // saves a sleep and a wake-up.
        spin_until(|| shared.posted.load(Ordering::Acquire) != seen);
        let job = {
            let mut st = shared.state.lock();
            loop {
                if st.shutdown {
                    return;
                }
                let posted = shared.posted.load(Ordering::Acquire);
                if posted != seen {
                    seen = posted;
                    if let Some(j) = st.job.clone() {
                        shared.active.fetch_add(1, Ordering::Release);
                        break j;
                    }
                }
                st.sleepers += 1;
                shared.wake.wait(&mut st);
                st.sleepers -= 1;
            }
        };
        let ok = catch_unwind(AssertUnwindSafe(|| job.help())).is_ok();
        drop(job);
        let mut st = shared.state.lock();
        st.panicked |= !ok;
        if shared.active.fetch_sub(1, Ordering::Release) == 1 {
            shared.idle.notify_all();
        }
    }
}

/// How long a thread spins for the other side before it sleeps.
const SPIN: std::time::Duration = std::time::Duration::from_micros(50);

/// Spins until `done()` or [`SPIN`] has passed.
fn spin_until(done: impl Fn() -> bool) {
    let start = std::time::Instant::now();
    while !done() {
        for _ in 0..64 {
            std::hint::spin_loop();
        }
        if start.elapsed() > SPIN {
            return;
        }
    }
}
