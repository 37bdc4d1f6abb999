#[test]
fn explore() {
    let out = std::path::Path::new("/tmp/explore/out");
    let t = std::time::Instant::now();
    let r = isocaster::reproduce::reproduce(out, &|s| eprintln!("{s}")).unwrap();
    eprintln!("elapsed {:?}, {} entries", t.elapsed(), r.entries.len());
}
