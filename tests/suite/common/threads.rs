//! Running the same work on one thread and on four, for the tests that parallel output is
//! byte-identical whatever the number of threads.

/// `f` run in a rayon pool of one thread, then of four.
pub fn on_one_and_four_threads<T: Send>(f: impl Fn() -> T + Send + Sync) -> (T, T) {
    let pool = |n| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(n)
            .build()
            .unwrap()
    };
    (pool(1).install(&f), pool(4).install(&f))
}
