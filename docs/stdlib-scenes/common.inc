// common.inc: the shared set for the stdlib documentation pictures (docs/stdlib.md).
// A neutral floor, one light, a soft background and a camera macro. Found by the
// scenes' #include through the including file's folder (the first place nsc searches).
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 4 }

// Camera looking at At from direction Dir (need not be unit) at distance Dist.
#macro Doc_Camera(At, Dir, Dist)
  camera {
    location At + Dist * vnormalize(Dir)
    look_at At
    right x * image_width / image_height
    angle 40
  }
#end

light_source { <-5, 9, -6> color rgb 1.1 }
background { color rgb <0.72, 0.76, 0.82> }
plane {
  y, 0
  pigment { checker color rgb <0.88, 0.87, 0.84> color rgb <0.76, 0.75, 0.72> scale 0.5 }
  finish { ambient 0.15 diffuse 0.75 }
}

#macro Doc_Finish(C)
  texture {
    pigment { color rgb C }
    finish { ambient 0.12 diffuse 0.7 phong 0.6 phong_size 60 }
  }
#end
