use halfcar_core::halfcar;

fn main() {
    let _car = halfcar!(axles: [2.38f32, -2.38]);
}
