use halfcar_core::halfcar;

fn main() {
    // Written non-zero, 0 in f64: not the centre of gravity the user meant.
    let _car = halfcar!(axles: [2.38, 1e-400, -2.38]);
}
