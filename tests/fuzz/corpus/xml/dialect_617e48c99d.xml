<scene>
    <group>
        <models>
            <model file="a.3d" diffR="0.8" diffG="0.8" diffB="0.15" specR="1" specG="0.5"
                   specB="0.25" emisR="0.1" emisG="0.2" emisB="0.3" ambR="0.05" ambG="0.06"
                   ambB="0.07" shininess="64" texture="earth.jpg" />
            <model file="b.3d" emissR="0.5" emissG="0.25" emissB="1" diffR="0.5" />
            <model file="c.3d" diffuseR="0.1" diffuseG="0.2" diffuseB="0.3" emissiveB="1" />
            <model file="d.3d" />
        </models>
    </group>
</scene>