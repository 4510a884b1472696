//! What the property tests share: a small deterministic random generator.

/// Xorshift64: the same sequence on every run, so a failing case can be replayed.
pub struct Rng(pub u64);

impl Rng {
    /// The next 64 random bits.
    pub fn bits(&mut self) -> u64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        self.0
    }

    /// A real in `lo..hi`.
    pub fn real(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * ((self.bits() >> 11) as f64 / (1_u64 << 53) as f64)
    }

    /// A vector with components in `-r..r`.
    pub fn vector(&mut self, r: f64) -> [f64; 3] {
        self.vector_in(-r, r)
    }

    /// A vector with components in `lo..hi`.
    pub fn vector_in(&mut self, lo: f64, hi: f64) -> [f64; 3] {
        [self.real(lo, hi), self.real(lo, hi), self.real(lo, hi)]
    }
}

/// The output of the registered algorithm `id` at the end of its run on `input`.
pub fn output_at_end(id: &str, input: &impl serde::Serialize) -> serde_json::Value {
    let algorithm = crate::find(id).expect("registered");
    let json = serde_json::to_value(input).expect("serializes");
    let mut run = algorithm.start(&json).expect("valid input");
    run.seek(run.total_steps());
    run.output()
}

/// `base` with the value at the JSON `path` (object keys and array indices, `["lights", "1",
/// "position"]`) replaced by `new`: one bad field in an otherwise valid input.
pub fn with_value(
    base: &serde_json::Value,
    path: &[&str],
    new: serde_json::Value,
) -> serde_json::Value {
    fn set(value: &mut serde_json::Value, path: &[&str], new: serde_json::Value) {
        match path.split_first() {
            None => *value = new,
            Some((key, rest)) => {
                let next = match key.parse::<usize>() {
                    Ok(index) => &mut value[index],
                    Err(_) => &mut value[*key],
                };
                set(next, rest, new);
            }
        }
    }
    let mut value = base.clone();
    set(&mut value, path, new);
    value
}
