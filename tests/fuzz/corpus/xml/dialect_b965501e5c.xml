<scene>
     <group>
          <translate X=5 Y=0 Z=2 />
          <models>
               <model file=@cone.3d@ />
               <model file=@sphere.3d@ />
          </models>
          <rotate X=5 Y=0 Z=2 />
          <models>
               <model file=@cone.3d@ />
          </models>
     </group>
</scene>