use halfcar_core::halfcar;

fn main() {
    // Every mistake is reported in one compile, each at its token.
    let _car = halfcar!(axle: [1e999, x, 1.0, 2.0, 2.0]);
}
