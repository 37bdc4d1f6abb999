//! Criterion benchmark of a whole optimisation job: the four-wheel thesis
//! problem (`problems/thesis-four-wheel.json`, default settings), on one
//! and on two threads. `cargo bench --bench job`.

use criterion::{Criterion, criterion_group, criterion_main};

use isocaster::optimize::{self, Job, Overrides, problem::JobMonitor};

fn bench_job(c: &mut Criterion) {
    let path =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("problems/thesis-four-wheel.json");
    let pf = isocaster::spec::read(&path).expect("shipped problem");
    let job = Job::prepare(&pf, &path, &Overrides::default()).expect("valid problem");
    let mut g = c.benchmark_group("job_thesis_four_wheel");
    g.sample_size(10);
    for threads in [1, 2] {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap();
        g.bench_function(format!("threads_{threads}"), |b| {
            b.iter(|| pool.install(|| optimize::run(&job, &JobMonitor::new())))
        });
    }
    g.finish();
}

criterion_group!(benches, bench_job);
criterion_main!(benches);
