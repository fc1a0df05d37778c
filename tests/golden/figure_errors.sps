body p {
  link base { shape = sphere(radius = 0.1 m); mass = 1 kg }
}
experiment e {
  record = [p.base.height, p.base.pos]
  figure ok { title = "Height and position"; signals = [p.base.height, p.base.pos[2]] }
  figure unrecorded { signals = [p.base.height, p.com] }
  figure empty { title = "nothing" }
  figure bad { title = 3; signals = [p.base.height]; differences = yes }
  figure ok { signals = [p.base.height] }
  figure lonely { signals = [p.base.height]; differences = true }
  figure typo { signals = [p.base.hieght] }
}
figure top { signals = [p.base.height] }
