# Plain box-girder tunnels like the paper's map (a), tunnel_a: four walls of one plate each,
# joined by L-beams at the corners, no rivets, no rust, no manhole plate; every dimension drawn.
# `sfnn-bench scene --family families/tunnel_a_like.yaml --index I --out DIR` exports scene I;
# each is drawn from its own stream (seed, I). The ranges, and why:
#   tunnel: the same size class as girder_b_like's (bridge box girders a climber can enter span
#     about 1.5-2.4 m wide and 1.2-2.0 m tall inside; tunnel_a is 1.8 x 1.5 m), 8-14 m long.
#   walls: one plate a wall, as tunnel_a; tilted up to 0.5 degree and offset up to 2 mm, the
#     tolerance of a welded cell's walls (tunnel_a's are exact).
#   L-beams: 80-120 mm equal-leg angles, 10 mm thick (tunnel_a: 100 x 10 mm).
#   base: on the floor's centre line 2.5-6 m from the open start (tunnel_a's floor_mid: 5 m of
#     its 10 m), so at least 2.5 m of tunnel lie ahead of the robot in every draw.
family:
  name: tunnel_a_like
  description: plain box-girder tunnels around the paper's map (a)
  seed: 21
  tunnel:
    width: [1.5, 2.4]
    height: [1.2, 2.0]
    length: [8.5, 14.0]
  walls:
    plates_per_wall: 1
    max_tilt_deg: [0.0, 0.5]
    max_offset: [0.0, 0.002]
  l_beams:
    leg: [0.08, 0.12]
    thickness: 0.010
  base:
    from_open_start: [2.5, 6.0]
