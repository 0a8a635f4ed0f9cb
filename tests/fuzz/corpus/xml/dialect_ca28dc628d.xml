<scene>
      <lights>
            <light type=@POINT@ posX=0 posY=10 posZ=0 />
      </lights>
      <group>
            <models>
                  <model file=@bla.3d@ diffR=0.8 diffG=0.8 diffB=0.15 />
                  <model file=@sphere.3d@ texture=@earth.jpg@/>
            </models>
      </group>
</scene>