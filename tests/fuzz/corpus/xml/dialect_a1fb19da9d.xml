<scene>
     <group>
          <translate X=5 Y=0 Z=2 />
          <rotate angle=45 axisX=0 axisY=1 axisZ=0 />
          <models>
               <model file=@sphere.3d@ />
          </models>
          <group>
               <translate Y=1 />
               <models>
                    <model file=@cone.3d@ />
               </models>
               <group>
                    <translate X=1 />
                    <models>
                          <model file=@cone.3d@ />
                    </models>
               </group>
          </group>
          <group>
               <translate X=1 />
               <models>
                    <model file=@cone.3d@ />
               </models>
          </group>
     </group>
</scene>