use halfcar_core::halfcar;

fn main() {
    let _car = halfcar!(axles: [2.38, -0.79, -0.79, -2.38]);
}
