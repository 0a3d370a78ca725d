use halfcar_core::halfcar;

fn main() {
    let _car = halfcar!(axles: [-2.38, 2.38]);
}
