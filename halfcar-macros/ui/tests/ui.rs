//! Every mistake in a `halfcar!` invocation is a compile error at the offending token, with a
//! message that quotes the expected syntax, and no secondary errors after it. One file per mistake
//! under `tests/ui/`, named after it; the expected compiler output is the `.stderr` beside it
//! (regenerate with `TRYBUILD=overwrite cargo test -p halfcar-macros-ui --test ui`, then
//! read every diff).

#[test]
fn halfcar_macro_mistakes_fail_to_compile() {
    let t = trybuild::TestCases::new();
    t.compile_fail("tests/ui/*.rs");
}
