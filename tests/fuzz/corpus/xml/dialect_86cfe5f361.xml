<scene>
    <lights>
        <light type="POINT" posX="0" posY="10" posZ="0" />
        <light type="DIRECTIONAL" dirX="1" dirY="1" dirZ="0" />
        <light type="SPOT" posX="1" posY="2" posZ="3" dirX="0" dirY="-1" dirZ="0" angle="30" />
    </lights>
    <group>
        <translate X="5" Z="2" />
        <rotate angle="45" axisY="1" />
        <scale X="1" Y="2" Z="3" />
        <models>
            <model file="sphere.3d" diffR="1" diffG="0.5" diffB="0" specR="0.2" specG="0.2"
                   specB="0.2" emisR="0.4" ambR="0.1" ambG="0.1" ambB="0.1" shininess="32"
                   texture="earth.jpg" />
            <model file="cone.3d" />
        </models>
        <group>
            <rotate time="10" axisY="1" />
            <translate time="5">
                <point X="1" /> <point Z="1" /> <point X="-1" /> <point Z="-1" />
            </translate>
            <lights><light type="POINT" posY="1" /></lights>
            <models><model file="box.3d" /></models>
        </group>
    </group>
    <group>
        <scale Y="0.5" />
    </group>
</scene>