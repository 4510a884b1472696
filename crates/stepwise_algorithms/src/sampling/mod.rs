//! Sample patterns for stochastic supersampling (script 11.3.5) and how to judge them: a pattern's
//! periodogram shows whether it aliases (spikes away from the centre) or trades aliasing for noise
//! (a dark disc around the centre, a flat field beyond it).

pub mod jitter;
pub mod periodogram;
pub mod poisson_disk;
pub mod spectrum;
